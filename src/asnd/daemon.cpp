// Locate-or-spawn. A registry is either spawning (asnd started it and keeps
// the requests that wait for it) or live (it called back; its connection is
// the registry channel, and a broken channel means a dead registry). Every
// request for a live registry asks it for its address first (ASNR-info), so
// asnd never relays a registry that stopped answering.
#include "asnd/daemon.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <utility>

#include "appcom/endpoint.hpp"
#include "appcom/errors.hpp"
#include "appcom/frame.hpp"
#include "appcom/limits.hpp"
#include "appcom/secret.hpp"
#include "asnd/names.hpp"
#include "asnd/request.hpp"
#include "asnd/spawn.hpp"

namespace asnd {
namespace {

using appcom::EventLoop;
using appcom::Frame;

std::string seconds(std::chrono::milliseconds ms) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", static_cast<double>(ms.count()) / 1000.0);
  return buf;
}

bool parse_number(const std::string& text, long min, long max, long& out) {
  if (text.empty() || text.size() > 18) return false;
  long v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + (c - '0');
  }
  if (v < min || v > max) return false;
  out = v;
  return true;
}

bool wildcard_host(const std::string& host) {
  return host.empty() || host == "0.0.0.0" || host == "::" || host == "*";
}

}  // namespace

Daemon::Daemon(EventLoop& loop, appcom::Listener& listener, appcom::Log& log, Settings settings)
    : loop_(loop), listener_(listener), log_(log), settings_(std::move(settings)) {
  loop_.watch(listener_.fd(), EventLoop::kReadable, [this](int, int) { on_accept(); });
  std::string note;
  settings_.max_connections = appcom::connection_budget(settings_.max_connections, &note);
  if (!note.empty()) log_.warn(note);
  stall_timer_ = loop_.every(std::chrono::milliseconds{250}, [this] {
    drop_stalled();
    tell_held();
  });
}

Daemon::~Daemon() {
  loop_.unwatch(listener_.fd());
  loop_.cancel(stall_timer_);
  for (auto& [id, c] : clients_) loop_.unwatch(c.fd);
  for (auto& [name, r] : registries_) {
    loop_.cancel(r.timer);
    for (auto& [seq, q] : r.queries) loop_.cancel(q.timer);
  }
}

// ---- connections -----------------------------------------------------------

// A user clearing the log folder between two runs takes asnd's log with it; asnd
// would go on writing into the removed file, unseen. Checked before what asnd does
// on an event (a connection, a frame, a child that ended) logs anything.
void Daemon::reopen_moved_log() {
  const std::string& path = settings_.log_file;
  struct stat named, open_now;
  if (path.empty() || (stat(path.c_str(), &named) == 0 && fstat(2, &open_now) == 0 &&
                       named.st_dev == open_now.st_dev && named.st_ino == open_now.st_ino))
    return;
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (!log_reopen_failed_)
      log_.error("the log " + path + " was removed or renamed, and cannot be opened again: " +
                 std::strerror(errno) + "; asnd tries again at every event");
    log_reopen_failed_ = true;
    return;
  }
  dup2(fd, 2);
  close(fd);
  log_reopen_failed_ = false;
  log_.warn("the log " + path + " was removed or renamed (or its directory was); it is open again (what "
            "was logged meanwhile went to the old file, and is lost if that was removed; registries "
            "already running write their lines there still, those spawned from now on write here)");
}

void Daemon::on_accept() {
  reopen_moved_log();
  for (;;) {
    std::error_code ec;
    auto conn = listener_.accept(ec);
    if (ec) {
      // Out of descriptors, most likely: pause accepting rather than spin.
      log_.error("cannot accept a connection: " + ec.message() + "; pausing for 100 ms");
      loop_.unwatch(listener_.fd());
      loop_.after(std::chrono::milliseconds{100}, [this] {
        loop_.watch(listener_.fd(), EventLoop::kReadable, [this](int, int) { on_accept(); });
      });
      return;
    }
    if (!conn) return;
    if (clients_.size() >= settings_.max_connections + started_registries() && !evict_idle()) {
      refuse(*conn);
      continue;
    }
    conn->set_max_payload(kMaxRequest);
    conn->set_output_limit(std::size_t{1} << 20);
    ConnId id = next_id_++;
    int fd = conn->fd();
    log_.debug("connection from " + conn->peer());
    Client& c = clients_[id];
    c.conn = std::move(conn);
    c.fd = fd;
    c.since = c.active = std::chrono::steady_clock::now();
    loop_.watch(fd, EventLoop::kReadable, [this, id](int, int mask) { on_io(id, mask); });
    if (!settings_.secret.empty()) {
      c.authenticated = false;
      c.challenge = appcom::make_challenge();
      send(id, appcom::challenge_frame(c.challenge));
    }
  }
}

// A registry asnd started keeps a place beyond the connection limit: for its
// call back while the spawn is under way, then for its channel. Without it a
// small limit (or descriptor budget) refuses the very registries asnd waits for.
std::size_t Daemon::started_registries() const {
  std::size_t n = 0;
  for (const auto& [name, r] : registries_) n += r.child > 0 ? 1 : 0;
  return n;
}

// Over the limit: closed at once (the unique_ptr goes out of scope in the
// caller), so idle connections cannot use up the descriptors. One log line
// a second at most, with the count.
void Daemon::refuse(appcom::Connection& conn) {
  if (!refused_.pass(std::chrono::steady_clock::now())) return;
  log_.warn("refused " + std::to_string(1 + refused_.take_held()) + " connection(s), the last from " +
            conn.peer() + ": " + std::to_string(clients_.size()) +
            " connections open, the limit (--max-connections)");
}

// Askers come, ask and go; a connection that holds no request, is no
// registry's channel and is not sending a frame only holds a place. With the
// table full, the one idle longest makes room for the newcomer, so
// connections left open (a leaking client, a flood) do not lock everyone
// out. Only when every connection is busy is the newcomer refused.
bool Daemon::evict_idle() {
  std::set<ConnId> waiting;
  for (const auto& [name, r] : registries_) {
    for (const Waiter& w : r.waiters) waiting.insert(w.client);
    for (const auto& [seq, q] : r.queries) waiting.insert(q.waiter.client);
  }
  auto idle = clients_.end();
  for (auto it = clients_.begin(); it != clients_.end(); ++it) {
    const Client& c = it->second;
    if (!c.registry.empty() || waiting.count(it->first) || c.conn->mid_frame_since()) continue;
    if (idle == clients_.end() || c.active < idle->second.active) idle = it;
  }
  if (idle == clients_.end()) return false;
  auto now = std::chrono::steady_clock::now();
  const std::string peer = idle->second.conn->peer();
  const auto quiet = std::chrono::duration_cast<std::chrono::milliseconds>(now - idle->second.active);
  drop(idle->first, "closed to make room for a new connection: idle for " + seconds(quiet) + " with " +
                        std::to_string(clients_.size()) + " connections open, the limit (--max-connections)",
       false);
  if (evicted_.pass(now))
    log_.warn("closed " + std::to_string(1 + evicted_.take_held()) + " idle connection(s), the last from " +
              peer + ", to make room for new ones: " + std::to_string(clients_.size() + 1) +
              " connections open, the limit (--max-connections)");
  return true;
}

// A peer that began a frame and has not finished it within the frame
// timeout is a slow-loris: dropped, with a line naming it. Idle peers
// between frames are left alone.
void Daemon::drop_stalled() {
  auto now = std::chrono::steady_clock::now();
  std::vector<ConnId> stalled;
  std::vector<ConnId> silent;
  for (auto& [id, c] : clients_) {
    auto since = c.conn->mid_frame_since();
    if (since && now - *since >= settings_.frame_timeout) stalled.push_back(id);
    else if (!c.authenticated && now - c.since >= settings_.frame_timeout) silent.push_back(id);
  }
  for (ConnId id : silent)
    drop(id, "refused: it did not answer the secret's challenge within the frame timeout", true);
  for (ConnId id : stalled)
    drop(id, "no complete frame within the frame timeout of " + seconds(settings_.frame_timeout) +
                 " (--frame-timeout)",
         true);
}

void Daemon::tell_held() {
  if (!told_.summary_due(std::chrono::steady_clock::now())) return;
  log_.info(std::to_string(told_.take_held()) + " more request and relay lines in the last second not logged one by one (" +
            std::to_string(told_.per_second()) + " a second are)");
}

void Daemon::on_io(ConnId id, int mask) {
  auto it = clients_.find(id);
  if (it == clients_.end()) return;
  reopen_moved_log();
  appcom::Connection& c = *it->second.conn;
  if (mask & EventLoop::kWritable) {
    if (auto ec = c.on_writable()) {
      drop(id, c.describe(ec), true);
      return;
    }
  }
  if (mask & EventLoop::kReadable) {
    std::vector<Frame> frames;
    std::error_code ec = c.on_readable(frames);
    std::string why = ec ? c.describe(ec) : std::string();
    if (!frames.empty()) it->second.active = std::chrono::steady_clock::now();
    for (Frame& f : frames) {
      on_frame(id, std::move(f));
      if (!clients_.count(id)) return;
    }
    if (ec) {
      bool clean = ec == appcom::errc::connection_closed;
      drop(id, clean ? "closed by the peer" : why, !clean);
      return;
    }
  }
  loop_.set_mask(it->second.fd, EventLoop::kReadable | (c.wants_write() ? EventLoop::kWritable : 0));
}

void Daemon::drop(ConnId id, const std::string& why, bool problem) {
  auto it = clients_.find(id);
  if (it == clients_.end()) return;
  Client c = std::move(it->second);
  clients_.erase(it);
  loop_.unwatch(c.fd);
  log_.write(problem ? appcom::Log::Level::warn : appcom::Log::Level::debug,
             "connection from " + c.conn->peer() + " ended: " + why);
  c.conn->close();
  if (!c.registry.empty()) registry_died(c.registry, "its channel broke (" + why + ")");
}

void Daemon::send(ConnId id, const Frame& f) {
  auto it = clients_.find(id);
  if (it == clients_.end()) return;  // the asker left before its answer was ready
  appcom::Connection& c = *it->second.conn;
  if (auto ec = c.send(f)) {
    std::string why = c.describe(ec);
    // Dropping now could pull the table out from under the caller: do it next round.
    loop_.after(std::chrono::milliseconds{0}, [this, id, why] { drop(id, why, true); });
    return;
  }
  loop_.set_mask(it->second.fd, EventLoop::kReadable | (c.wants_write() ? EventLoop::kWritable : 0));
}

void Daemon::answer(ConnId id, const Frame& request, const std::string& text, bool error) {
  if (error) log_.warn(text);
  reply(id, request, text, error);
}

void Daemon::answer(const Waiter& w, const std::string& text, bool error) {
  answer(w.client, w.request, text, error);
}

void Daemon::fail_waiters(const std::vector<Waiter>& waiters, const std::string& message) {
  log_.error(message);
  for (const Waiter& w : waiters) reply(w.client, w.request, message, true);
}

void Daemon::reply(ConnId id, const Frame& request, const std::string& text, bool error) {
  if (!request.has(appcom::kReplyExpected)) return;  // a notification: nobody to tell
  Frame f = appcom::make_reply(request, text, error);
  f.flags |= appcom::kString;
  send(id, f);
}

// ---- requests --------------------------------------------------------------

void Daemon::on_frame(ConnId id, Frame f) {
  Client& client = clients_.at(id);
  if (!client.authenticated) {
    // The handshake's answer comes first; nothing else is even looked at.
    if (!appcom::response_ok(f, settings_.secret, client.challenge)) {
      drop(id, "refused: it did not prove it holds the secret", true);
      return;
    }
    client.authenticated = true;
    client.challenge.clear();
    send(id, appcom::accepted_frame());
    return;
  }
  if (f.has(appcom::kReply)) {
    on_reply(id, f);
    return;
  }
  const std::string peer = clients_.at(id).conn->peer();
  if (!f.has(appcom::kString)) {
    answer(id, f, "asnd: request from " + peer + " is not a string frame (a Tcl command)", true);
    return;
  }
  std::vector<std::string> w;
  std::string err;
  if (!split_request(f.payload, w, err)) {
    answer(id, f, "asnd: bad request from " + peer + ": " + err + ": \"" + printable(f.payload, 80) + "\"",
           true);
    return;
  }
  if (told_.pass(std::chrono::steady_clock::now())) log_.info("request from " + peer + ": " + printable(f.payload));
  const std::string& cmd = w[0];
  auto usage = [&](const std::string& args) {
    answer(id, f, "asnd: wrong # args: should be \"" + cmd + (args.empty() ? "" : " " + args) + "\"", true);
  };
  if (cmd == "ASND-registry-info") {
    if (w.size() != 2) return usage("name");
    registry_info(id, f, w[1]);
  } else if (cmd == "ASND-register-registry") {
    if (w.size() != 5) return usage("name host port pid");
    register_registry(id, f, w);
  } else if (cmd == "ASND-registry-failed") {
    if (w.size() != 4) return usage("name pid message");
    registry_failed(id, f, w);
  } else if (cmd == "ASND-list") {
    if (w.size() != 1) return usage("");
    list(id, f);
  } else if (cmd == "ASND-ping") {
    if (w.size() != 1) return usage("");
    answer(id, f, "pong");
  } else {
    answer(id, f,
           "asnd: unknown request \"" + printable(cmd, 60) +
               "\": expected ASND-registry-info, ASND-register-registry, ASND-registry-failed, ASND-list or "
               "ASND-ping",
           true);
  }
}

void Daemon::registry_info(ConnId id, const Frame& req, const std::string& name) {
  std::string why;
  if (!valid_registry_name(name, why)) {
    answer(id, req, "asnd: bad registry name \"" + printable(name, 80) + "\": " + why, true);
    return;
  }
  locate(name, Waiter{id, req});
}

void Daemon::locate(const std::string& name, Waiter w) {
  auto it = registries_.find(name);
  if (it == registries_.end()) {
    spawn(name, {std::move(w)});
  } else if (!it->second.live) {
    log_.info("request joins the spawn of registry " + name + " already under way");
    it->second.waiters.push_back(std::move(w));
  } else {
    ask_info(name, std::move(w));
  }
}

void Daemon::list(ConnId id, const Frame& req) {
  std::vector<std::string> items;
  for (auto& [name, r] : registries_)
    if (r.live) items.push_back(merge_list({name, r.host, std::to_string(r.port), std::to_string(r.pid)}));
  answer(id, req, merge_list(items));
}

void Daemon::register_registry(ConnId id, const Frame& req, const std::vector<std::string>& w) {
  const std::string& name = w[1];
  const std::string& host = w[2];
  std::string why;
  long port = 0, pid = 0;
  if (!valid_registry_name(name, why)) {
    answer(id, req, "asnd: bad registry name \"" + printable(name, 80) + "\": " + why, true);
    return;
  }
  if (host.empty() || host.find_first_of(" \t\r\n{}") != std::string::npos) {
    answer(id, req, "asnd: bad host \"" + printable(host, 80) + "\" for registry " + name, true);
    return;
  }
  if (!parse_number(w[3], 1, 65535, port)) {
    answer(id, req, "asnd: bad port \"" + printable(w[3], 40) + "\": expected an integer from 1 to 65535", true);
    return;
  }
  if (!parse_number(w[4], 1, 0x7fffffffL, pid)) {
    answer(id, req, "asnd: bad pid \"" + printable(w[4], 40) + "\": expected a positive integer", true);
    return;
  }
  Client& c = clients_.at(id);
  if (!c.registry.empty() && c.registry != name) {
    answer(id, req, "asnd: this connection is already the channel of registry " + c.registry, true);
    return;
  }
  auto it = registries_.find(name);
  if (it != registries_.end() && it->second.live && it->second.channel != id) {
    const Registry& old = it->second;
    answer(id, req,
           "asnd: registry " + name + " is already registered (pid " + std::to_string(old.pid) + " at " +
               appcom::format_endpoint(old.host, old.port) + ")",
           true);
    return;
  }

  if (it != registries_.end() && it->second.ending && it->second.child == static_cast<pid_t>(pid)) {
    answer(id, req,
           "asnd: registry " + name + " (pid " + std::to_string(pid) +
               ") was taken for dead and is being stopped; a new one starts once it has ended",
           true);
    return;
  }
  std::vector<Waiter> waiters;
  pid_t child = children_.count(static_cast<pid_t>(pid)) ? static_cast<pid_t>(pid) : 0;
  Registry fresh;
  if (it != registries_.end() && it->second.live) {
    fresh = std::move(it->second);  // the same channel again: keep its queries
    if (child == 0) child = fresh.child;
  } else if (it != registries_.end()) {
    Registry& spawning = it->second;
    loop_.cancel(spawning.timer);
    waiters = std::move(spawning.waiters);
    if (child == 0 && spawning.child > 0) {
      if (spawning.templated) {
        child = spawning.child;  // e.g. the ssh that runs it: the pid reported is the remote one
      } else {
        // A registry from before a restart came back while asnd was starting a new one.
        log_.info("registry " + name + " came back by itself; stopping the one being spawned (pid " +
                  std::to_string(spawning.child) + ")");
        signal_group(spawning.child, SIGTERM);
      }
    }
  }
  fresh.live = true;
  fresh.host = host;
  fresh.port = static_cast<std::uint16_t>(port);
  fresh.pid = pid;
  fresh.channel = id;
  fresh.child = child;
  fresh.command.clear();
  fresh.waiters.clear();
  fresh.timer = 0;
  registries_[name] = std::move(fresh);
  c.registry = name;
  log_.info("registry " + name + " registered: " + appcom::format_endpoint(host, static_cast<std::uint16_t>(port)) +
            ", pid " + std::to_string(pid) + ", channel from " + c.conn->peer() +
            (child ? "" : " (not started by this asnd)"));
  answer(id, req, "ok");
  const std::string relayed = merge_list({relay_host(host, id), std::to_string(port)});
  for (const Waiter& waiter : waiters) answer(waiter, relayed);
  if (!waiters.empty())
    log_.info("relayed registry " + name + " to " + std::to_string(waiters.size()) + " waiting request(s)");
}

// A registry asnd is spawning says why it cannot start (its logs taken by
// another registry of its name, say): the requests waiting for it get that
// in their answer, not only its exit status.
void Daemon::registry_failed(ConnId id, const Frame& req, const std::vector<std::string>& w) {
  const std::string& name = w[1];
  long pid = 0;
  auto it = registries_.find(name);
  if (!parse_number(w[2], 1, 0x7fffffffL, pid) || it == registries_.end() || it->second.live ||
      it->second.ending || (!it->second.templated && it->second.child != static_cast<pid_t>(pid))) {
    answer(id, req,
           "asnd: no spawn of registry " + printable(name, 80) + " by pid " + printable(w[2], 40) +
               " is under way",
           true);
    return;
  }
  it->second.failure = printable(w[3], 1000);
  answer(id, req, "ok");
}

// ---- live registries -------------------------------------------------------

void Daemon::ask_info(const std::string& name, Waiter w) {
  Registry& r = registries_.at(name);
  auto cit = clients_.find(r.channel);
  if (cit == clients_.end()) {
    registry_died(name, "its channel is gone");
    locate(name, std::move(w));
    return;
  }
  Frame q;
  q.flags = appcom::kString | appcom::kReplyExpected;
  q.seq = cit->second.conn->next_seq();
  q.payload = "ASNR-info";
  std::uint32_t seq = q.seq;
  auto timer = loop_.after(settings_.info_timeout, [this, name, seq] { info_timed_out(name, seq); });
  r.queries[seq] = Query{std::move(w), timer};
  send(r.channel, q);
}

void Daemon::on_reply(ConnId id, const Frame& f) {
  Client& c = clients_.at(id);
  auto rit = c.registry.empty() ? registries_.end() : registries_.find(c.registry);
  if (rit == registries_.end() || !rit->second.live) {
    log_.warn("unexpected reply from " + c.conn->peer() + " (seq " + std::to_string(f.seq) + ") ignored");
    return;
  }
  const std::string name = rit->first;
  Registry& r = rit->second;
  auto qit = r.queries.find(f.seq);
  if (qit == r.queries.end()) {
    log_.warn("reply from registry " + name + " to no question of asnd (seq " + std::to_string(f.seq) + ")");
    return;
  }
  Query q = std::move(qit->second);
  r.queries.erase(qit);
  loop_.cancel(q.timer);
  if (f.has(appcom::kError)) {
    answer(q.waiter, "asnd: registry " + name + " could not give its address: " + printable(f.payload), true);
    return;
  }
  std::vector<std::string> words;
  std::string err;
  long port = 0;
  if (!split_request(f.payload, words, err) || words.size() != 2 || !parse_number(words[1], 1, 65535, port)) {
    answer(q.waiter,
           "asnd: registry " + name + " answered ASNR-info with \"" + printable(f.payload, 80) +
               "\", expected HOST PORT",
           true);
    return;
  }
  r.host = words[0];
  r.port = static_cast<std::uint16_t>(port);
  const std::string host = relay_host(words[0], id);
  if (told_.pass(std::chrono::steady_clock::now()))
    log_.info("relaying registry " + name + " at " + appcom::format_endpoint(host, r.port));
  answer(q.waiter, merge_list({host, words[1]}));
}

void Daemon::info_timed_out(const std::string& name, std::uint32_t seq) {
  auto it = registries_.find(name);
  if (it == registries_.end() || !it->second.live || !it->second.queries.count(seq)) return;
  Registry& r = it->second;
  log_.warn("registry " + name + " (pid " + std::to_string(r.pid) + ") did not answer ASNR-info within " +
            seconds(settings_.info_timeout) + ": taking it for dead");
  if (r.child > 0) {
    // A stopped process takes SIGTERM only once it runs again: SIGCONT wakes it to end.
    signal_group(r.child, SIGTERM);
    signal_group(r.child, SIGCONT);
    r.ending = children_.count(r.child) > 0;
  }
  // Dropping the channel lands in registry_died(), which respawns for this request.
  drop(r.channel, "no answer to ASNR-info", true);
}

void Daemon::registry_died(const std::string& name, const std::string& why) {
  auto it = registries_.find(name);
  if (it == registries_.end() || !it->second.live) return;
  Registry r = std::move(it->second);
  registries_.erase(it);
  log_.warn("registry " + name + " (pid " + std::to_string(r.pid) + " at " +
            appcom::format_endpoint(r.host, r.port) + ") is gone: " + why);
  std::vector<Waiter> waiters;
  for (auto& [seq, q] : r.queries) {
    loop_.cancel(q.timer);
    waiters.push_back(std::move(q.waiter));
  }
  if (auto cit = clients_.find(r.channel); cit != clients_.end()) {
    cit->second.registry.clear();  // so the drop below does not come back here
    drop(r.channel, "registry " + name + " is gone", false);
  }
  if (r.ending) {
    // Until its process has ended, requests for the name wait here (child_exited() respawns).
    const pid_t pid = r.child;
    log_.info("registry " + name + ": waiting for its process " + std::to_string(pid) +
              " to end before starting a new one (it holds the registry's logs)");
    Registry& e = registries_[name];
    e = Registry{};
    e.waiters = std::move(waiters);
    e.child = pid;
    e.ending = true;
    e.timer = loop_.after(settings_.info_timeout, [this, name, pid] {
      auto it = registries_.find(name);
      if (it == registries_.end() || !it->second.ending || it->second.child != pid) return;
      it->second.timer = 0;
      log_.warn("registry " + name + "'s process " + std::to_string(pid) + " did not end within " +
                seconds(settings_.info_timeout) + " of SIGTERM: sending SIGKILL");
      signal_group(pid, SIGKILL);
    });
    return;
  }
  if (!waiters.empty()) {
    log_.info("respawning registry " + name + " for " + std::to_string(waiters.size()) + " waiting request(s)");
    spawn(name, std::move(waiters));
  }
}

// ---- spawning --------------------------------------------------------------

std::string Daemon::relay_host(const std::string& host, ConnId channel) const {
  if (!wildcard_host(host)) return host;
  // A registry listening on every address is reached where its channel comes from.
  auto it = clients_.find(channel);
  if (it == clients_.end()) return host;
  appcom::Endpoint ep;
  std::string err;
  if (appcom::parse_endpoint(it->second.conn->peer(), ep, err)) return ep.host;
  return host;
}

void Daemon::spawn(const std::string& name, std::vector<Waiter> waiters) {
  // Each registry is a process that stays while asnd runs: names asked for
  // in a loop (a typo, a generated name) must not start them without end.
  if (registries_.size() >= settings_.max_registries) {
    fail_waiters(waiters, "asnd: cannot start registry " + name + ": " + std::to_string(registries_.size()) +
                              " registries are running or starting, the limit (--max-registries " +
                              std::to_string(settings_.max_registries) + "); ASND-list names them");
    return;
  }
  const std::string host = settings_.config.host_for(name);
  const std::vector<std::string> tmpl = settings_.config.template_for(host);
  std::vector<std::string> argv;
  if (tmpl.empty()) {
    argv = {settings_.asnr, "--name", name, "--daemon", settings_.daemon_address, "--listen", "127.0.0.1:0"};
    if (!settings_.secret_file.empty()) {
      argv.push_back("--secret-file");
      argv.push_back(settings_.secret_file);
    }
  } else {
    appcom::Endpoint local;
    std::string err;
    appcom::parse_endpoint(settings_.daemon_address, local, err);
    SpawnVars v;
    v.name = name;
    v.host = host;
    v.daemon_host = host == kLocalHost ? local.host : settings_.advertise_host;
    v.daemon_port = std::to_string(local.port);
    v.daemon = appcom::format_endpoint(v.daemon_host, local.port);
    v.asnr = settings_.asnr;
    v.log_dir = settings_.log_dir;
    v.secret_file = settings_.secret_file;
    argv = expand_template(tmpl, v);
  }
  std::string err;
  // asnr's own `asnr NAME listening on` line on stdout, untimed, only repeated its process log's
  // `registry NAME listening on` in asnd's log: asnd learns the address from the call back.
  pid_t pid = spawn_process(argv, !tmpl.empty(), settings_.child_mask, err, tmpl.empty());
  if (pid < 0) {
    const std::string msg = "asnd: cannot spawn registry " + name + ": " + err + " (command: " +
                            format_command(argv) + ")";
    fail_waiters(waiters, msg);
    return;
  }
  children_[pid] = name;
  Registry& r = registries_[name];
  r = Registry{};
  r.command = argv;
  r.waiters = std::move(waiters);
  r.child = pid;
  r.templated = !tmpl.empty();
  r.timer = loop_.after(settings_.spawn_timeout, [this, name, pid] {
    auto it = registries_.find(name);
    if (it == registries_.end() || it->second.live || it->second.child != pid) return;
    it->second.timer = 0;
    // The whole group: a template's wrapper script would otherwise leave what it started running.
    signal_group(pid, SIGTERM);
    spawn_failed(name, "still running; asnd stopped it", true);
  });
  log_.info("spawning registry " + name + (host == kLocalHost ? "" : " on " + host) + " (pid " +
            std::to_string(pid) + "): " + format_command(argv));
}

void Daemon::spawn_failed(const std::string& name, const std::string& how, bool timed_out) {
  auto it = registries_.find(name);
  if (it == registries_.end() || it->second.live) return;
  Registry r = std::move(it->second);
  registries_.erase(it);
  loop_.cancel(r.timer);
  const std::string msg = "asnd: registry " + name + " did not call back " +
                          (timed_out ? "within " + seconds(settings_.spawn_timeout) : "before its process ended") +
                          " (spawned: " + format_command(r.command) + "; " + how + ")" +
                          (r.failure.empty() ? "" : ": " + r.failure);
  fail_waiters(r.waiters, msg);
}

void Daemon::child_exited(pid_t pid, int status) {
  reopen_moved_log();
  auto cit = children_.find(pid);
  if (cit == children_.end()) {
    log_.debug("reaped process " + std::to_string(pid) + ": " + describe_status(status));
    return;
  }
  const std::string name = cit->second;
  children_.erase(cit);
  auto it = registries_.find(name);
  if (it != registries_.end() && it->second.child == pid) {
    if (it->second.ending) {
      std::vector<Waiter> waiters = std::move(it->second.waiters);
      loop_.cancel(it->second.timer);
      registries_.erase(it);
      log_.info("process " + std::to_string(pid) + " (registry " + name + ", taken for dead) ended: " +
                describe_status(status));
      if (!waiters.empty()) {
        log_.info("respawning registry " + name + " for " + std::to_string(waiters.size()) +
                  " waiting request(s)");
        spawn(name, std::move(waiters));
      }
      return;
    }
    if (!it->second.live) {
      spawn_failed(name, describe_status(status), false);  // its one line names the status
      return;
    }
    registry_died(name, "its process ended (" + describe_status(status) + ")");
    return;
  }
  log_.info("process " + std::to_string(pid) + " (started for registry " + name + ") ended: " +
            describe_status(status));
}

}  // namespace asnd
