#include "asn/dispatcher/server.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <algorithm>
#include <cstdio>

#include "appcom/endpoint.hpp"
#include "appcom/errors.hpp"
#include "appcom/limits.hpp"
#include "appcom/secret.hpp"

namespace asn::reg {

using appcom::Frame;

namespace {
constexpr std::chrono::seconds kRegistrationWait{10};  // for asnd's answer to a registration
}  // namespace

Server::Server(std::string name, appcom::Log& plog)
    : plog_(plog), registry_(std::move(name), this, &plog) {
  // Agents in a closed loop answer within tens of microseconds: stay awake
  // that long after a message rather than sleep and be woken.
  loop_.set_spin(std::chrono::microseconds(200));
}

Server::~Server() {
  for (auto& [id, p] : peers_) {
    loop_.unwatch(p.fd);
  }
  if (listener_) loop_.unwatch(listener_->fd());
}

bool Server::listen(const appcom::Endpoint& at, std::string& err) {
  std::error_code ec;
  listener_ = appcom::Listener::listen(at.host, at.port, ec, &err);
  if (!listener_) return false;
  host_ = at.host;
  loop_.watch(listener_->fd(), appcom::EventLoop::kReadable, [this](int, int) { accept_all(); });
  return true;
}

bool Server::open_logs(const std::string& dir, std::string& err) {
  if (!registry_.open_logs(dir, err)) return false;
  watch_logs();
  return true;
}

// The watch holds the registry's log files; a new run opens new ones.
void Server::watch_logs() {
  log_watch_ = LogWatch();
  watched_run_ = registry_.run();
  const std::vector<std::string> paths = registry_.log_paths();  // .log, then .jsonl
  if (paths.empty()) return;
  log_watch_.add(paths[0], registry_, false, true);
  log_watch_.add(paths[1], registry_, true, true);
}

std::string Server::info() const {
  std::string host = host_;
  if (host.empty() || host == "*" || host == "0.0.0.0" || host == "::") {
    auto it = peers_.find(daemon_peer_);
    host = "127.0.0.1";
    if (it != peers_.end() && it->second.conn && !it->second.conn->closed()) {
      appcom::Endpoint local;
      std::string err;
      if (appcom::parse_endpoint(appcom::local_of(it->second.conn->fd()), local, err)) host = local.host;
    }
  }
  return host + " " + std::to_string(port());
}

void Server::set_limits(std::size_t max_connections, std::chrono::milliseconds frame_timeout) {
  std::string note;
  max_connections_ = appcom::connection_budget(max_connections, &note);
  if (!note.empty()) plog_.warn(note);
  frame_timeout_ = frame_timeout;
}

std::uint64_t Server::add_peer(std::unique_ptr<appcom::Connection> conn, bool daemon) {
  std::uint64_t id = next_peer_++;
  int fd = conn->fd();
  Peer& p = peers_[id];
  p.id = id;
  p.conn = std::move(conn);
  p.fd = fd;
  p.daemon = daemon;
  loop_.watch(fd, appcom::EventLoop::kReadable, [this, id](int, int mask) { on_io(id, mask); });
  return id;
}

void Server::check_logs() {
  // An ended run's logs are done with: the next run opens its own.
  if (registry_.run_ended()) return;
  if (watched_run_ != registry_.run()) watch_logs();
  for (const LogWatch::Finding& f : log_watch_.check(registry_.steps())) {
    if (f.fault) plog_.error(f.text);
    else plog_.warn(f.text);
  }
}

void Server::accept_all() {
  // A new agent may be a new run, after its user cleared the log directory:
  // whatever it registers belongs in a log that is there.
  check_logs();
  for (;;) {
    std::error_code ec;
    auto conn = listener_->accept(ec);
    if (ec) {
      plog_.warn("accept failed: " + ec.message());
      return;
    }
    if (!conn) return;
    std::size_t agents = peers_.size() - (daemon_peer_ != 0 ? 1 : 0);
    if (agents >= max_connections_) {
      refuse(std::move(conn));
      continue;
    }
    plog_.debug("connection from " + conn->peer());
    std::uint64_t id = add_peer(std::move(conn), false);
    Peer& p = peers_[id];
    p.since = Clock::now();
    if (!secret_.empty()) {
      p.authenticated = false;
      p.challenge = appcom::make_challenge();
      if (auto e = p.conn->send(appcom::challenge_frame(p.challenge))) {
        p.broken = true;
        p.why = p.conn->describe(e);
      }
    }
  }
}

// Over the limit: closed at once, so idle connections cannot eat the
// descriptors. One log line a second at most, with the count.
void Server::refuse(std::unique_ptr<appcom::Connection> conn) {
  if (!refused_.pass(Clock::now())) return;
  plog_.warn("refused " + std::to_string(1 + refused_.take_held()) + " connection(s), the last from " + conn->peer() +
             ": " + std::to_string(max_connections_) + " connections open, the limit (--max-connections)");
}

// A peer that began a frame and has not finished it within the frame
// timeout holds a buffer and a slot for nothing: a slow-loris. Idle peers
// between frames are left alone.
void Server::drop_stalled(Clock::time_point now) {
  if (now < next_stall_check_) return;
  next_stall_check_ = now + std::chrono::milliseconds(250);
  for (auto& [id, p] : peers_) {
    if (p.broken || p.conn->closed()) continue;
    if (!p.authenticated && now - p.since >= frame_timeout_) {
      p.broken = true;
      p.why = "refused: " + p.conn->peer() + " did not answer the secret's challenge within the frame timeout";
      continue;
    }
    auto since = p.conn->mid_frame_since();
    if (!since || now - *since < frame_timeout_) continue;
    p.broken = true;
    char secs[32];
    std::snprintf(secs, sizeof secs, "%g", static_cast<double>(frame_timeout_.count()) / 1000.0);
    p.why = "no complete frame from " + p.conn->peer() + " within the frame timeout of " + secs +
            " s (--frame-timeout)";
  }
}

void Server::on_io(std::uint64_t id, int mask) {
  auto it = peers_.find(id);
  if (it == peers_.end() || it->second.broken) return;
  Peer& p = it->second;
  if (mask & appcom::EventLoop::kWritable) {
    std::error_code ec = p.conn->on_writable();
    if (ec) {
      p.broken = true;
      p.why = p.conn->describe(ec);
      return;
    }
  }
  if (mask & appcom::EventLoop::kReadable) {
    std::vector<Frame> frames;
    std::error_code ec = p.conn->on_readable(frames);
    for (Frame& f : frames) inbox_.push_back({id, std::move(f)});
    if (ec) {
      p.broken = true;
      p.why = ec == appcom::errc::connection_closed ? "connection closed by " + p.conn->peer()
                                                     : p.conn->describe(ec);
    }
  }
}

// Appendix A: the daemon first, then unregistered (control) agents and
// newcomers, then everyone else; within each, in the order received.
void Server::service() {
  std::vector<Inbound> batch;
  batch.swap(inbox_);
  auto rank = [this](const Inbound& in) {
    auto it = peers_.find(in.peer);
    if (it != peers_.end() && it->second.daemon) return 0;
    if (in.frame.has(appcom::kReply)) return 2;
    Agent* a = registry_.agent_at(in.peer, in.frame.source);
    return !a || a->role == Role::control ? 1 : 2;
  };
  std::stable_sort(batch.begin(), batch.end(),
                   [&](const Inbound& x, const Inbound& y) { return rank(x) < rank(y); });
  for (const Inbound& in : batch) handle(in);
}

void Server::handle(const Inbound& in) {
  auto it = peers_.find(in.peer);
  if (it == peers_.end() || it->second.broken) return;
  Peer& p = it->second;
  const Frame& f = in.frame;
  if (!p.authenticated) {
    // The handshake's answer comes first; nothing else is even looked at.
    if (!appcom::response_ok(f, secret_, p.challenge)) {
      p.broken = true;
      p.why = "refused: " + p.conn->peer() + " did not prove it holds the secret";
      return;
    }
    p.authenticated = true;
    p.challenge.clear();
    if (auto e = p.conn->send(appcom::accepted_frame())) {
      p.broken = true;
      p.why = p.conn->describe(e);
    }
    return;
  }
  if (f.has(appcom::kReply)) {
    auto r = p.replies.find(f.seq);
    if (r == p.replies.end()) return;
    std::uint64_t agent = r->second;
    p.replies.erase(r);
    if (p.daemon && f.seq == daemon_register_seq_) {
      if (f.has(appcom::kError) && !registered_ && registry_.agent_count() == 0) {
        // A registry no agent can reach through asnd has no reason to run.
        plog_.error("asnd refused the registration: " + f.payload + "; the registry stops");
        daemon_refused_ = stopping_ = true;
      } else if (f.has(appcom::kError)) {
        plog_.error("asnd refused the registration: " + f.payload);
      } else {
        registered_ = true;
        plog_.info("registered with asnd as " + registry_.name());
      }
      return;
    }
    registry_.answered(agent, f.seq, f.has(appcom::kError), f.payload);
    return;
  }
  if (f.destination != 0) {
    // Tag 0 is this process; the registry hosts no agents a peer could address.
    reply(in.peer, f, "frames to the registry go to tag 0 (the registry itself), not tag " +
                          std::to_string(f.destination), true);
    return;
  }
  Caller c;
  c.peer = in.peer;
  c.tag = f.source;
  if (p.daemon) {
    c.role = Role::daemon;
  } else if (Agent* a = registry_.agent_at(in.peer, f.source)) {
    c.role = a->role;
    c.agent = a->id;
  } else if (f.source == 0) {
    // Tag 0 is the peer process itself (protocol.md): it cannot become an agent.
    reply(in.peer, f, "frames from tag 0 come from the process itself, not an agent: an agent needs a tag from 1", true);
    return;
  } else {
    c.role = Role::newcomer;
  }
  Outcome out = registry_.evaluate(c, f.payload);
  if (out.ok && out.reply_at_step > registry_.steps()) {
    deferred_.push_back({out.reply_at_step, in.peer, f});
    return;
  }
  reply(in.peer, f, out.text, !out.ok);
}

void Server::reply(std::uint64_t id, const Frame& request, const std::string& text, bool error) {
  if (!request.has(appcom::kReplyExpected)) return;
  auto it = peers_.find(id);
  // A connection whose last agent has just left (ASNR-unregister) is closed once it has the
  // answer: asna waits for it, and used to see the connection close instead, and reconnect.
  if (it == peers_.end() || (it->second.broken && !it->second.emptied)) return;
  registry_.flush_logs();  // the log holds everything before the answer
  Frame r = appcom::make_reply(request, text, error);
  r.flags |= appcom::kString;
  if (const std::size_t limit = it->second.conn->max_payload(); r.payload.size() > limit) {
    const std::string why = "answer too large for one frame (" + std::to_string(r.payload.size()) +
                            " bytes, at most " + std::to_string(limit) + ")";
    r = appcom::make_reply(request, why, true);
    r.flags |= appcom::kString;
  }
  std::error_code ec = it->second.conn->send(r);
  if (!ec && it->second.emptied) ec = it->second.conn->flush(std::chrono::milliseconds(1000));
  if (ec && ec != appcom::errc::send_too_large) {
    it->second.broken = true;
    it->second.why = it->second.conn->describe(ec);
  }
}

void Server::answer_deferred(bool all) {
  std::uint64_t now = registry_.steps();
  std::vector<Deferred> keep;
  for (Deferred& d : deferred_) {
    if (all || d.step <= now) {
      reply(d.peer, d.request, std::to_string(now), false);
    } else {
      keep.push_back(std::move(d));
    }
  }
  deferred_.swap(keep);
}

std::uint32_t Server::send(const Agent& agent, const std::string& payload, bool expect_reply) {
  auto it = peers_.find(agent.peer);
  if (it == peers_.end() || it->second.broken) return 0;
  Peer& p = it->second;
  registry_.flush_logs();
  Frame f;
  f.flags = appcom::kString | (expect_reply ? appcom::kReplyExpected : appcom::kNonBlocking);
  f.destination = agent.tag;
  f.seq = expect_reply ? p.conn->next_seq() : 0;
  f.payload = payload;
  std::error_code ec = p.conn->send(f);
  if (ec) {
    p.broken = true;
    p.why = p.conn->describe(ec);
    return 0;
  }
  if (expect_reply) p.replies[f.seq] = agent.id;
  return f.seq;
}

void Server::forget(const Agent& agent) {
  auto it = peers_.find(agent.peer);
  if (it == peers_.end()) return;
  Peer& p = it->second;
  // A broken connection is dropped whole with its replies: no walk over them
  // for each of its agents (which made losing 100,000 agents quadratic).
  if (p.broken) return;
  for (auto r = p.replies.begin(); r != p.replies.end();) {
    r = r->second == agent.id ? p.replies.erase(r) : std::next(r);
  }
  if (!registry_.has_agents_on(p.id)) {
    // No agent left on it: write what is queued (ASNA-amputated), then close.
    p.conn->flush(std::chrono::milliseconds(1000));
    p.broken = p.emptied = true;
    p.why = "no agent left on the connection";
  }
}

// Closes broken connections; their agents are amputated at once.
void Server::reap() {
  for (;;) {
    auto it = std::find_if(peers_.begin(), peers_.end(), [](auto& kv) { return kv.second.broken; });
    if (it == peers_.end()) return;
    std::uint64_t id = it->first;
    std::string why = it->second.why;
    bool daemon = it->second.daemon;
    loop_.unwatch(it->second.fd);
    it->second.conn->close();
    plog_.info("closing connection " + std::to_string(id) + ": " + why);
    if (daemon) {
      daemon_peer_ = 0;
      daemon_lost_ = true;
      daemon_failure_logged_ = false;
      daemon_retry_ = Clock::now() + std::chrono::seconds(1);
      plog_.warn("lost the asnd channel: " + why + "; retrying every second");
    } else {
      // The reason goes into the JSONL trace, which must not depend on ports or
      // timing (lockstep runs are byte-identical); the detail is in the process log.
      registry_.peer_lost(id, "connection broke");
    }
    peers_.erase(id);
  }
}

void Server::sync_masks() {
  for (auto& [id, p] : peers_) {
    if (p.broken || p.conn->closed()) continue;
    int mask = appcom::EventLoop::kReadable | (p.conn->wants_write() ? appcom::EventLoop::kWritable : 0);
    loop_.set_mask(p.conn->fd(), mask);
  }
}

void Server::keep_daemon_channel(Clock::time_point now) {
  if (!daemon_ || daemon_peer_ != 0 || now < daemon_retry_) return;
  daemon_retry_ = now + std::chrono::seconds(1);
  std::error_code ec;
  std::string why;
  auto conn = appcom::Connection::connect(daemon_->host, daemon_->port,
                                          std::chrono::milliseconds(1000), ec, &why);
  if (!conn) {
    if (!daemon_failure_logged_) plog_.warn("cannot reach asnd: " + why + "; retrying every second");
    daemon_failure_logged_ = true;
    // Started by an asnd that ended before the registry reached it: nobody will
    // ever be sent here, and without this it retried for ever.
    if (spawner_ > 0 && !daemon_lost_ && ::kill(spawner_, 0) != 0 && errno == ESRCH) {
      plog_.warn("the asnd that started this registry (pid " + std::to_string(spawner_) + ") is gone");
      daemon_lost_ = true;
    }
    return;
  }
  if (!secret_.empty() && appcom::authenticate(*conn, secret_, std::chrono::milliseconds(1000), &why)) {
    if (!daemon_failure_logged_) plog_.warn("cannot reach asnd: " + why + "; retrying every second");
    daemon_failure_logged_ = true;
    return;
  }
  daemon_peer_ = add_peer(std::move(conn), true);
  daemon_lost_ = false;
  Peer& p = peers_[daemon_peer_];
  Frame f;
  f.flags = appcom::kString | appcom::kReplyExpected;
  f.seq = daemon_register_seq_ = p.conn->next_seq();
  f.payload = "ASND-register-registry " + registry_.name() + " " + info() + " " +
              std::to_string(::getpid());
  p.replies[f.seq] = 0;
  daemon_asked_ = now;
  daemon_silence_logged_ = false;
  ec = p.conn->send(f);
  if (ec) {
    p.broken = true;
    p.why = p.conn->describe(ec);
  }
  daemon_failure_logged_ = false;
}

// A --daemon that takes the connection and never answers (not an asnd: a port
// another program holds, or a stuck asnd) used to leave the registry unfound
// without a word. asnd answers a registration at once.
void Server::warn_unanswered_registration(Clock::time_point now) {
  if (daemon_peer_ == 0 || daemon_silence_logged_ || now - daemon_asked_ < kRegistrationWait) return;
  auto it = peers_.find(daemon_peer_);
  if (it == peers_.end() || it->second.replies.count(daemon_register_seq_) == 0) return;
  daemon_silence_logged_ = true;
  plog_.warn("asnd at " + appcom::format_endpoint(daemon_->host, daemon_->port) +
             " has not answered the registration within " + std::to_string(kRegistrationWait.count()) +
             " s: it may not be an asnd, and no agent can find this registry through it");
}

// Both worked out from the value in force, so a new rate or ping-interval
// counts from the last step or check at once (a long one set by mistake
// and then shortened does not keep the registry waiting).
Clock::time_point Server::next_step() const {
  const double rate = registry_.tunables().rate;
  if (rate <= 0) return last_step_;  // as fast as possible
  return last_step_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
}

Clock::time_point Server::next_check() const {
  return last_check_ + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(registry_.tunables().ping_interval));
}

std::chrono::milliseconds Server::wait_time(Clock::time_point now) const {
  using std::chrono::milliseconds;
  auto until = [now](Clock::time_point t) {
    return std::max(milliseconds(0), std::chrono::duration_cast<milliseconds>(t - now));
  };
  milliseconds wait(200);  // also how soon a stop request is seen
  if (!inbox_.empty()) return milliseconds(0);
  if (registry_.wants_step()) wait = std::min(wait, until(next_step()));
  wait = std::min(wait, until(next_check()));
  if (daemon_ && daemon_peer_ == 0) wait = std::min(wait, until(daemon_retry_));
  return wait;
}

void Server::run(const volatile bool& stop_requested, volatile bool* hangup) {
  auto now = Clock::now();
  last_check_ = now;
  while (!stopping_ && !stop_requested) {
    if (hangup && *hangup) {
      *hangup = false;
      plog_.info("SIGHUP ignored: the registry serves on (SIGTERM or SIGINT stops it)");
    }
    now = Clock::now();
    keep_daemon_channel(now);
    sync_masks();
    loop_.run_once(wait_time(now));
    // 1. the daemon's, the control agents' and the other agents' messages
    service();
    warn_unanswered_registration(Clock::now());
    drop_stalled(Clock::now());
    reap();
    answer_deferred(false);
    // 2. one step, if spreading is on and it is due
    now = Clock::now();
    if (registry_.wants_step() && now >= next_step()) {
      const Clock::time_point due = next_step();
      registry_.step();
      last_step_ = step_taken(due, now, registry_.tunables().rate);
      answer_deferred(false);
    }
    if (!registry_.spreading()) answer_deferred(true);
    // 3. the disabled agents, when due
    if (now >= next_check()) {
      registry_.check_disabled(now);
      check_logs();
      last_check_ = now;
    }
    reap();
    // Whatever this turn logged reaches the files before the loop sleeps:
    // one write per turn (a turn runs at most one step), never one per line.
    registry_.flush_logs();
    // A registry outlives its asnd to serve its agents; with none left it
    // has nobody to serve and nobody to be found by, and a new asnd (with
    // other settings, say) should spawn a registry of its own.
    if (daemon_lost_ && daemon_peer_ == 0 && registry_.agent_count() == 0) {
      plog_.info("asnd is gone and no agent is left: the registry stops");
      stopping_ = true;
    }
  }
  answer_deferred(true);
  for (auto& [id, p] : peers_) {
    if (!p.broken && !p.conn->closed()) p.conn->flush(std::chrono::milliseconds(1000));
  }
}

}  // namespace asn::reg
