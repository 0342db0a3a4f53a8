// The daemon proper: a table of registries by name, the connections of
// everyone talking to asnd, and the locate-or-spawn logic of the thesis'
// registration process (Ch. 4), all driven by one appcom::EventLoop.
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "appcom/connection.hpp"
#include "appcom/event_loop.hpp"
#include "appcom/listener.hpp"
#include "appcom/log.hpp"
#include "appcom/throttle.hpp"
#include "asnd/config.hpp"

namespace asnd {

inline constexpr std::size_t kMaxRequest = 64 * 1024;  // asnd's messages are one line

struct Settings {
  std::string asnr;            // the registry executable for local spawns
  Config config;
  std::string daemon_address;  // "HOST:PORT" local registries call back
  std::string advertise_host;  // the host remote registries call back
  std::string log_dir;         // for {log-dir}
  std::string log_file;        // --log, absolute; empty: no log file (it is on fd 2)
  std::chrono::milliseconds spawn_timeout{10000};
  std::chrono::milliseconds info_timeout{5000};
  std::chrono::milliseconds frame_timeout{10000};  // a peer mid-frame longer is dropped
  std::size_t max_connections = 1024;              // more are closed at once
  std::size_t max_registries = 256;                // live or being started at once
  std::string secret;       // non-empty: every connection passes the handshake first
  std::string secret_file;  // handed to local registries (--secret-file)
  sigset_t child_mask{};       // the signal mask spawned registries start with
};

class Daemon {
 public:
  Daemon(appcom::EventLoop& loop, appcom::Listener& listener, appcom::Log& log, Settings settings);
  ~Daemon();
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;

  // A child of asnd ended (the caller reaps it with waitpid).
  void child_exited(pid_t pid, int status);

 private:
  using ConnId = std::uint64_t;
  // Each request and relay has an info line, up to this many a second; past
  // it they are counted, and one line a second says how many (a flood of
  // requests would otherwise fill the disk with the log).
  static constexpr std::size_t kRequestLinesPerSecond = 50;
  struct Client {
    std::unique_ptr<appcom::Connection> conn;
    int fd = -1;           // kept: the connection forgets it when it closes
    std::string registry;  // set when this connection is a registry's channel
    bool authenticated = true;  // false until the handshake, when there is a secret
    std::string challenge;
    std::chrono::steady_clock::time_point since{};
    std::chrono::steady_clock::time_point active{};  // accepted, or its last frame
  };
  // A request that waits for a registry's address.
  struct Waiter {
    ConnId client;
    appcom::Frame request;
  };
  struct Query {  // an ASNR-info in flight on a registry channel
    Waiter waiter;
    appcom::EventLoop::TimerId timer;
  };
  struct Registry {
    bool live = false;
    // live
    std::string host;
    std::uint16_t port = 0;
    long pid = 0;       // as the registry reported it
    ConnId channel = 0;
    std::map<std::uint32_t, Query> queries;
    // spawning
    std::vector<std::string> command;
    std::vector<Waiter> waiters;
    appcom::EventLoop::TimerId timer = 0;
    pid_t child = 0;    // the process asnd started for it, if any
    bool templated = false;  // started through a spawn template (child may not be the registry)
    // Taken for dead while its process still runs (stopped, or stuck): the
    // next one is started only once that process has ended, as it holds the
    // registry's logs until then (a second registry of its name refuses them).
    bool ending = false;
    std::string failure;  // what the spawned registry said before it ended (ASND-registry-failed)
  };

  void on_accept();
  // The log file removed or renamed: opened again at its path, on fd 2.
  void reopen_moved_log();
  void refuse(appcom::Connection& conn);
  // The table is full: closes the connection idle longest, if one is; false if none.
  bool evict_idle();
  std::size_t started_registries() const;
  void drop_stalled();
  // The line a second that counts the request and relay lines held back.
  void tell_held();
  void on_io(ConnId id, int mask);
  void on_frame(ConnId id, appcom::Frame f);
  void on_reply(ConnId id, const appcom::Frame& f);
  void drop(ConnId id, const std::string& why, bool problem);
  void send(ConnId id, const appcom::Frame& f);
  // An error answer is also logged, as a warning.
  void answer(ConnId id, const appcom::Frame& request, const std::string& text, bool error = false);
  void answer(const Waiter& w, const std::string& text, bool error = false);
  // One failure for every waiter: logged once, as an error, then sent to each.
  void fail_waiters(const std::vector<Waiter>& waiters, const std::string& message);
  void reply(ConnId id, const appcom::Frame& request, const std::string& text, bool error);

  void registry_info(ConnId id, const appcom::Frame& req, const std::string& name);
  void register_registry(ConnId id, const appcom::Frame& req, const std::vector<std::string>& words);
  void registry_failed(ConnId id, const appcom::Frame& req, const std::vector<std::string>& words);
  void list(ConnId id, const appcom::Frame& req);

  // Relays registry `name` to w: asks it if live, joins or starts its spawn if not.
  void locate(const std::string& name, Waiter w);
  void ask_info(const std::string& name, Waiter w);
  void info_timed_out(const std::string& name, std::uint32_t seq);
  void registry_died(const std::string& name, const std::string& why);
  // Starts registry `name` for the given waiters; on failure answers them.
  void spawn(const std::string& name, std::vector<Waiter> waiters);
  // A spawn that ended (timed_out false) or outlived the spawn timeout: every waiter is told how.
  void spawn_failed(const std::string& name, const std::string& how, bool timed_out);
  std::string relay_host(const std::string& host, ConnId channel) const;

  appcom::EventLoop& loop_;
  appcom::Listener& listener_;
  appcom::Log& log_;
  Settings settings_;
  std::map<ConnId, Client> clients_;
  std::map<std::string, Registry> registries_;
  std::map<pid_t, std::string> children_;  // pid -> the registry it was started for
  ConnId next_id_ = 1;
  appcom::Throttle refused_{1};  // connections refused: a line a second, with the count
  appcom::Throttle evicted_{1};  // idle connections closed for newcomers: likewise
  appcom::Throttle told_{kRequestLinesPerSecond};  // request and relay lines
  bool log_reopen_failed_ = false;  // said once, until it can be opened again
  appcom::EventLoop::TimerId stall_timer_ = 0;
};

}  // namespace asnd
