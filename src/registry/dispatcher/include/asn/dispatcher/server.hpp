// The networked registry: one listening port, many connections, many
// agents per connection (tags), the optional asnd channel, and the
// Appendix A inner loop that ties them to the Registry.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "appcom/connection.hpp"
#include "appcom/endpoint.hpp"
#include "appcom/event_loop.hpp"
#include "appcom/listener.hpp"
#include "appcom/log.hpp"
#include "appcom/throttle.hpp"
#include "asn/dispatcher/log_watch.hpp"
#include "asn/dispatcher/registry.hpp"

namespace asn::reg {

class Server : public Outbox {
 public:
  Server(std::string name, appcom::Log& plog);
  ~Server() override;

  bool listen(const appcom::Endpoint& at, std::string& err);
  bool open_logs(const std::string& dir, std::string& err);
  bool logs_taken() const { return registry_.logs_taken(); }
  // Registers with asnd at `daemon` and keeps the channel up from then on.
  void use_daemon(const appcom::Endpoint& daemon) { daemon_ = daemon; }
  // The pid of the asnd that started this registry (ASN_ASND_PID): once it is
  // gone and asnd cannot be reached, the registry counts its asnd as lost.
  void set_spawner(pid_t pid) { spawner_ = pid; }
  std::uint16_t port() const { return listener_ ? listener_->port() : 0; }
  Registry& registry() { return registry_; }
  // At most max agents' connections at once (lowered to fit the descriptor
  // limit); a peer mid-frame for longer than frame_timeout is dropped.
  void set_limits(std::size_t max_connections, std::chrono::milliseconds frame_timeout);
  // From now on every connection must pass the shared-secret handshake
  // before anything it sends is evaluated; the asnd channel passes it too.
  void set_secret(std::string secret) { secret_ = std::move(secret); }

  // The inner loop, until ASNR-shutdown or stop_requested() turns true.
  // A hangup (SIGHUP) turned true is logged as ignored and turned false.
  void run(const volatile bool& stop_requested, volatile bool* hangup = nullptr);
  // asnd refused the registry's first registration (its name is taken, or
  // not one asnd takes): run() returned at once, and the process should fail.
  bool refused() const { return daemon_refused_; }

  // Outbox
  std::uint32_t send(const Agent& agent, const std::string& payload, bool expect_reply) override;
  void forget(const Agent& agent) override;
  std::string info() const override;
  void shutdown() override { stopping_ = true; }

 private:
  struct Peer {
    std::uint64_t id = 0;
    std::unique_ptr<appcom::Connection> conn;
    int fd = -1;  // kept: appcom closes a failed connection itself
    bool daemon = false;
    bool broken = false;
    bool emptied = false;  // broken since its last agent left: the answer to that message still goes
    std::string why;                                  // why it broke
    std::unordered_map<std::uint32_t, std::uint64_t> replies;  // seq we sent -> agent
    bool authenticated = true;  // false until the handshake, when there is a secret
    std::string challenge;
    Clock::time_point since{};  // accepted at
  };
  struct Inbound {
    std::uint64_t peer;
    appcom::Frame frame;
  };
  struct Deferred {
    std::uint64_t step;
    std::uint64_t peer;
    appcom::Frame request;
  };

  void check_logs();  // the log watch, its findings into the process log
  void watch_logs();  // (again) the registry's log files, of its current run
  void accept_all();
  void refuse(std::unique_ptr<appcom::Connection> conn);
  void drop_stalled(Clock::time_point now);
  void on_io(std::uint64_t peer, int mask);
  void service();
  void handle(const Inbound& in);
  void reply(std::uint64_t peer, const appcom::Frame& request, const std::string& text, bool error);
  void answer_deferred(bool all);
  void reap();
  void sync_masks();
  void keep_daemon_channel(Clock::time_point now);
  void warn_unanswered_registration(Clock::time_point now);
  std::chrono::milliseconds wait_time(Clock::time_point now) const;
  Clock::time_point next_step() const;   // when spreading next takes a step
  Clock::time_point next_check() const;  // when disabled agents are next checked
  std::uint64_t add_peer(std::unique_ptr<appcom::Connection> conn, bool daemon);

  appcom::Log& plog_;
  Registry registry_;
  LogWatch log_watch_;
  std::uint64_t watched_run_ = 0;
  appcom::EventLoop loop_;
  std::unique_ptr<appcom::Listener> listener_;
  std::string host_;
  std::map<std::uint64_t, Peer> peers_;
  std::uint64_t next_peer_ = 1;
  std::vector<Inbound> inbox_;
  std::vector<Deferred> deferred_;
  bool stopping_ = false;
  bool daemon_refused_ = false;
  bool registered_ = false;  // asnd took the registration once

  std::optional<appcom::Endpoint> daemon_;
  std::uint64_t daemon_peer_ = 0;
  Clock::time_point daemon_retry_{};
  bool daemon_failure_logged_ = false;
  bool daemon_lost_ = false;  // the channel broke, and no asnd has taken it since
  pid_t spawner_ = 0;
  std::uint32_t daemon_register_seq_ = 0;
  Clock::time_point daemon_asked_{};      // when the registration was sent
  bool daemon_silence_logged_ = false;    // its going unanswered is logged

  std::string secret_;
  std::size_t max_connections_ = 1024;
  std::chrono::milliseconds frame_timeout_{10000};
  appcom::Throttle refused_{1};  // connections refused: a line a second, with the count
  Clock::time_point next_stall_check_{};

  Clock::time_point last_step_{};   // of a step taken while spreading
  Clock::time_point last_check_{};  // of disabled agents (and of the logs)
};

}  // namespace asn::reg
