// Process control with fork/exec and poll; no shell anywhere.
#include "harness.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "appcom/connection.hpp"
#include "appcom/endpoint.hpp"
#include "asnd/request.hpp"
#include "support/agent_client.hpp"

extern char** environ;

namespace asnd_test {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

TempDir::TempDir() {
  std::string pattern = (fs::temp_directory_path() / ("asnd-test-" + std::string(6, 'X'))).string();
  REQUIRE(mkdtemp(pattern.data()) != nullptr);
  path = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  fs::remove_all(path, ignored);
}

std::string TempDir::write(const std::string& name, const std::string& text, bool executable) const {
  const std::string file = path + "/" + name;
  std::ofstream(file) << text;
  if (executable) fs::permissions(file, fs::perms::owner_all, fs::perm_options::add);
  return file;
}

std::string TempDir::read(const std::string& name) const {
  std::ifstream in(path + "/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

namespace {

std::vector<std::string> environment(const std::map<std::string, std::string>& extra) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    std::string kv = *e;
    std::string key = kv.substr(0, kv.find('='));
    if (key == "ASN_LOG_DIR" || extra.count(key)) continue;
    env.push_back(kv);
  }
  for (auto& [k, v] : extra) env.push_back(k + "=" + v);
  return env;
}

pid_t start(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env, int out_fd,
            int err_fd) {
  std::vector<std::string> envs = environment(env);
  std::vector<char*> args, envp;
  for (auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  for (auto& e : envs) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  pid_t parent = getpid();
  pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);  // no daemon outlives a killed test
    if (getppid() != parent) _exit(127);
    int null = open("/dev/null", O_RDONLY);
    dup2(null, 0);
    if (out_fd >= 0) dup2(out_fd, 1);
    if (err_fd >= 0) dup2(err_fd, 2);
    execve(args[0], args.data(), envp.data());
    _exit(127);
  }
  return pid;
}

int decode(int st) { return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st); }

int wait_or_kill(pid_t pid) {
  auto deadline = std::chrono::steady_clock::now() + 60s;
  int st = 0;
  for (;;) {
    pid_t r = waitpid(pid, &st, WNOHANG);
    if (r == pid) return decode(st);
    if (r < 0) return -1;
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &st, 0);
      FAIL("process " << pid << " still running after a minute");
      return -1;
    }
    std::this_thread::sleep_for(10ms);
  }
}

}  // namespace

Process::Process(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
                 const std::string& stderr_path) {
  int p[2];
  REQUIRE(pipe2(p, O_CLOEXEC) == 0);
  int err = -1;
  if (!stderr_path.empty()) err = open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  pid_ = start(argv, env, p[1], err);
  close(p[1]);
  if (err >= 0) close(err);
  out_ = p[0];
}

Process::~Process() {
  if (status_ < 0 && pid_ > 0) {
    kill(pid_, SIGKILL);
    int st;
    waitpid(pid_, &st, 0);
  }
  if (out_ >= 0) close(out_);
}

bool Process::read_line(std::string& line) {
  auto deadline = std::chrono::steady_clock::now() + 60s;
  for (;;) {
    auto nl = buffered_.find('\n');
    if (nl != std::string::npos) {
      line = buffered_.substr(0, nl);
      buffered_.erase(0, nl + 1);
      return true;
    }
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd pfd{out_, POLLIN, 0};
    if (poll(&pfd, 1, static_cast<int>(left.count())) <= 0) continue;
    char buf[4096];
    ssize_t n = ::read(out_, buf, sizeof buf);
    if (n <= 0) return false;
    buffered_.append(buf, static_cast<std::size_t>(n));
  }
}

void Process::signal(int sig) {
  if (status_ < 0) kill(pid_, sig);
}

int Process::wait() {
  if (status_ < 0) status_ = wait_or_kill(pid_);
  return status_;
}

Outcome run(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env) {
  int o[2], e[2];
  REQUIRE(pipe2(o, O_CLOEXEC) == 0);
  REQUIRE(pipe2(e, O_CLOEXEC) == 0);
  pid_t pid = start(argv, env, o[1], e[1]);
  close(o[1]);
  close(e[1]);
  Outcome r;
  pollfd fds[2] = {{o[0], POLLIN, 0}, {e[0], POLLIN, 0}};
  int open_fds = 2;
  auto deadline = std::chrono::steady_clock::now() + 60s;
  while (open_fds > 0 && std::chrono::steady_clock::now() < deadline) {
    if (poll(fds, 2, 1000) <= 0) continue;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      char buf[4096];
      ssize_t n = ::read(fds[i].fd, buf, sizeof buf);
      if (n <= 0) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      } else {
        (i == 0 ? r.out : r.err).append(buf, static_cast<std::size_t>(n));
      }
    }
  }
  for (auto& f : fds)
    if (f.fd >= 0) close(f.fd);
  r.status = wait_or_kill(pid);
  return r;
}

std::unique_ptr<appcom::Connection> connect_to(const std::string& address) {
  appcom::Endpoint ep;
  std::string err;
  REQUIRE(appcom::parse_endpoint(address, ep, err));
  std::error_code ec;
  auto c = appcom::Connection::connect(ep.host, ep.port, 10s, ec, &err);
  INFO(err);
  REQUIRE(c);
  return c;
}

appcom::Frame ask(const std::string& address, const std::string& request) {
  auto c = connect_to(address);
  appcom::Frame req, reply;
  req.flags = appcom::kString;
  req.payload = request;
  std::error_code ec = c->request(req, reply, 60s);
  INFO(request << ": " << c->describe(ec));
  REQUIRE(!ec);
  return reply;
}

std::unique_ptr<appcom::Connection> send_request(const std::string& address, const std::string& request,
                                                 std::uint32_t* seq) {
  auto c = connect_to(address);
  appcom::Frame f;
  f.flags = appcom::kString | appcom::kReplyExpected;
  f.seq = c->next_seq();
  f.payload = request;
  REQUIRE_FALSE(c->send(f));
  REQUIRE_FALSE(c->flush(10s));
  if (seq != nullptr) *seq = f.seq;
  return c;
}

std::vector<std::string> split(const std::string& tcl_list) {
  std::vector<std::string> words;
  std::string err;
  if (!asnd::split_request(tcl_list, words, err)) words.clear();
  return words;
}

std::vector<std::vector<std::string>> list_registries(const std::string& address) {
  appcom::Frame reply = ask(address, "ASND-list");
  REQUIRE_FALSE(reply.has(appcom::kError));
  std::vector<std::vector<std::string>> rows;
  for (const std::string& item : split(reply.payload)) rows.push_back(split(item));
  return rows;
}

bool eventually(const std::function<bool()>& cond) {
  auto deadline = std::chrono::steady_clock::now() + 30s;
  while (std::chrono::steady_clock::now() < deadline) {
    if (cond()) return true;
    std::this_thread::sleep_for(50ms);
  }
  return cond();
}

bool process_exists(pid_t pid) { return kill(pid, 0) == 0 || errno != ESRCH; }

bool running(pid_t pid) {
  if (!process_exists(pid)) return false;
  // Plain read(2): a process that exits between open and read makes read fail
  // with ESRCH, which a std::ifstream turns into an exception (here often in a
  // destructor). Gone is simply not running.
  int fd = ::open(("/proc/" + std::to_string(pid) + "/stat").c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  char buf[512];
  ssize_t n = ::read(fd, buf, sizeof buf);
  ::close(fd);
  if (n <= 0) return false;
  std::string text(buf, static_cast<std::size_t>(n));
  auto paren = text.rfind(')');
  return paren == std::string::npos || paren + 2 >= text.size() || text[paren + 2] != 'Z';
}

std::string bin(const std::string& program) { return std::string(ASN_BIN_DIR) + "/" + program; }

// The program a process runs (its argv[0]), "" if it is gone.
static std::string program_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline");
  std::string first;
  std::getline(in, first, '\0');
  return first;
}

// The "spawning registry NAME[ on HOST] (pid N): COMMAND" lines of asnd's
// log, for one name (or every name when name is empty).
static std::vector<Spawn> spawns_in(const std::string& log, const std::string& name) {
  std::vector<Spawn> out;
  std::istringstream in(log);
  const std::string mark = "info: spawning registry ";
  for (std::string line; std::getline(in, line);) {
    auto at = line.find(mark);
    if (at == std::string::npos) continue;
    std::istringstream words(line.substr(at + mark.size()));
    std::string who;
    words >> who;
    if (!name.empty() && who != name) continue;
    auto pid_at = line.find("(pid ", at);
    auto colon = line.find("): ", pid_at);
    if (pid_at == std::string::npos || colon == std::string::npos) continue;
    out.push_back({static_cast<pid_t>(std::stol(line.substr(pid_at + 5, colon - pid_at - 5))), line.substr(colon + 3)});
  }
  return out;
}

Asnd::Asnd(const std::vector<std::string>& extra_args, Registries kind, std::string asnd)
    : registries(kind), extra(extra_args), program(asnd.empty() ? bin("asnd") : std::move(asnd)) {
  logs = dir.path + "/logs";
  start(extra, "127.0.0.1:0");
}

void Asnd::start(const std::vector<std::string>& more, const std::string& listen) {
  std::vector<std::string> argv = {program, "--foreground", "--listen", listen, "--log", dir.path + "/asnd.log",
                                   "--log-dir", logs};
  // asnd refuses an option given twice: a test's own --asnr replaces the default.
  if (registries != Registries::beside && std::find(more.begin(), more.end(), "--asnr") == more.end()) {
    argv.push_back("--asnr");
    argv.push_back(bin(registries == Registries::real ? "asnr" : "asnd-faulty-registry"));
  }
  argv.insert(argv.end(), more.begin(), more.end());
  proc = std::make_unique<Process>(argv, std::map<std::string, std::string>{}, dir.path + "/asnd.stderr");
  REQUIRE(proc->read_line(address));
  INFO(dir.read("asnd.stderr"));
  REQUIRE(address.rfind("127.0.0.1:", 0) == 0);
}

// The pids of the registries asnd lists; empty if it does not answer. Never fails the test.
static std::vector<pid_t> listed_pids(const std::string& address) {
  std::vector<pid_t> pids;
  appcom::Endpoint ep;
  std::string err;
  std::error_code ec;
  if (!appcom::parse_endpoint(address, ep, err)) return pids;
  auto c = appcom::Connection::connect(ep.host, ep.port, 5s, ec);
  if (!c) return pids;
  appcom::Frame req, reply;
  req.flags = appcom::kString;
  req.payload = "ASND-list";
  if (c->request(req, reply, 10s) || reply.has(appcom::kError)) return pids;
  for (const std::string& row : split(reply.payload)) {
    auto w = split(row);
    if (w.size() == 4) pids.push_back(static_cast<pid_t>(std::stol(w[3])));
  }
  return pids;
}

Asnd::~Asnd() {
  // Registries outlive asnd by design: stop the ones this test reached.
  if (proc) {
    for (pid_t pid : listed_pids(address)) {
      kill(pid, SIGTERM);
      eventually([pid] { return !running(pid); });
    }
  }
  if (proc) {
    proc->signal(SIGTERM);
    int status = proc->wait();
    // A clean stop: also what a sanitizer build reports through.
    INFO(dir.read("asnd.stderr"));
    CHECK(status == 0);
  }
  // And any it started that never registered (if that pid is still the program it started).
  for (const Spawn& s : spawns_in(dir.read("asnd.log"), ""))
    if (running(s.pid) && s.command.rfind(program_of(s.pid) + " ", 0) == 0) kill(s.pid, SIGKILL);
}

std::vector<Spawn> Asnd::spawns(const std::string& name) const { return spawns_in(log(), name); }

std::vector<pid_t> Asnd::spawned_pids(const std::string& name) const {
  std::vector<pid_t> pids;
  for (const Spawn& s : spawns(name)) pids.push_back(s.pid);
  return pids;
}

std::unique_ptr<asn::test::AgentClient> sensor_agent(const std::vector<std::string>& host_port,
                                                     const std::string& proposition) {
  REQUIRE(host_port.size() == 2);
  auto agent = std::make_unique<asn::test::AgentClient>(host_port[0],
                                                        static_cast<std::uint16_t>(std::stoi(host_port[1])));
  asn::test::Reply r = agent->request(1, "ASNR-register-sensor " + proposition + " T");
  INFO(r.text);
  REQUIRE(r.ok);
  return agent;
}

void Asnd::check_is_registry(const std::vector<std::string>& host_port, const std::string& name) const {
  const std::string probe = "reached-" + std::to_string(getpid()) + "-" + std::to_string(++probes_);
  sensor_agent(host_port, probe);
  // The registry flushes its log before it answers.
  CHECK(dir.read("logs/" + name + ".log").find(probe) != std::string::npos);
}

}  // namespace asnd_test
