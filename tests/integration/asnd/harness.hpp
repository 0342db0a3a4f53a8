#pragma once
// Real processes and real sockets for the asnd tests: start asnd (or any
// program), read what it prints, ask it things over appcom.
#include <sys/types.h>

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "appcom/connection.hpp"
#include "appcom/frame.hpp"
#include "support/agent_client.hpp"

namespace asnd_test {

// A fresh directory, removed with everything in it afterwards.
struct TempDir {
  std::string path;
  TempDir();
  ~TempDir();
  std::string write(const std::string& name, const std::string& text, bool executable = false) const;
  std::string read(const std::string& name) const;  // "" if missing
};

// A child process with its stdout on a pipe and its stderr in a file (or
// inherited). Its environment is the test's, without ASN_LOG_DIR, plus env.
class Process {
 public:
  Process(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env = {},
          const std::string& stderr_path = {});
  ~Process();  // SIGKILL and reap if still running
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  // The next line of stdout; false at EOF or after a minute without one.
  bool read_line(std::string& line);
  void signal(int sig);
  // Exit status, or 128+N for signal N. Kills the process after a minute.
  int wait();

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string buffered_;
  int status_ = -1;
};

struct Outcome {
  int status = -1;
  std::string out, err;
};
// Runs a program to its end, collecting stdout and stderr.
Outcome run(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env = {});

// A fresh connection to address; fails the test if there is none.
std::unique_ptr<appcom::Connection> connect_to(const std::string& address);
// One request on a fresh connection; fails the test if no reply comes.
appcom::Frame ask(const std::string& address, const std::string& request);
// One request on a fresh connection, sent and not waited for: the
// connection (which must stay open for the answer to matter) and, in *seq,
// the request's sequence number.
std::unique_ptr<appcom::Connection> send_request(const std::string& address, const std::string& request,
                                                 std::uint32_t* seq = nullptr);
// ASND-list as {name host port pid} rows.
std::vector<std::vector<std::string>> list_registries(const std::string& address);
std::vector<std::string> split(const std::string& tcl_list);

// Polls cond every 50 ms for up to 30 s; returns its last value.
// A sensor agent for `proposition` (value T) on the registry at {host, port},
// registered (REQUIREd); it stays until the client is destroyed.
std::unique_ptr<asn::test::AgentClient> sensor_agent(const std::vector<std::string>& host_port,
                                                     const std::string& proposition);

bool eventually(const std::function<bool()>& cond);
bool process_exists(pid_t pid);  // alive or a zombie
bool running(pid_t pid);         // alive and not a zombie

std::string bin(const std::string& program);  // ASN_BIN_DIR/program

// Which program asnd spawns as its registries.
enum class Registries {
  real,    // asnr
  faulty,  // asnd-faulty-registry: its name picks how it fails
  beside,  // no --asnr: the asnr beside the asnd run (an installed one, say)
};

// One registry process asnd started, as its log tells it.
struct Spawn {
  pid_t pid = -1;
  std::string command;  // the command line, as asnd logged it
};

// asnd in the foreground at 127.0.0.1:0, its log and the registries'
// ASN_LOG_DIR in a temp dir. Stops every registry it lists or started, then
// itself, when it goes.
struct Asnd {
  TempDir dir;
  std::string logs;  // the registries' ASN_LOG_DIR
  std::unique_ptr<Process> proc;
  std::string address;

  explicit Asnd(const std::vector<std::string>& extra = {}, Registries registries = Registries::real,
                std::string program = {});
  ~Asnd();
  // Starts (again) with the same directories; listen overrides --listen.
  void start(const std::vector<std::string>& extra, const std::string& listen);
  std::string log() const { return dir.read("asnd.log"); }
  // The registries named `name` that asnd started, in order ("spawning
  // registry" lines of its log).
  std::vector<Spawn> spawns(const std::string& name) const;
  std::vector<pid_t> spawned_pids(const std::string& name) const;
  // Fails the test unless host:port is the real registry `name`: an agent
  // registered there appears in that registry's own log.
  void check_is_registry(const std::vector<std::string>& host_port, const std::string& name) const;

  Registries registries;
  std::vector<std::string> extra;
  std::string program;  // the asnd to run: the build's own unless a test names another

 private:
  mutable int probes_ = 0;
};

}  // namespace asnd_test
