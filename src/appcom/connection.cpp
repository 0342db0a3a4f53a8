// A framed connection: an output queue, an incremental parser, and blocking
// helpers built on poll(2) for callers without an event loop.
#include "appcom/connection.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "appcom/endpoint.hpp"
#include "appcom/errors.hpp"
#include "socket.hpp"

namespace appcom {

std::unique_ptr<Connection> Connection::connect(const std::string& host, std::uint16_t port,
                                                std::chrono::milliseconds timeout,
                                                std::error_code& ec, std::string* why) {
  std::string detail, peer;
  int fd = net::connect_tcp(host, port, timeout, ec, detail, peer);
  if (fd < 0) {
    if (why) *why = describe_error(ec, peer, detail);
    return nullptr;
  }
  return std::make_unique<Connection>(fd, peer);
}

Connection::Connection(int fd, std::string peer) : fd_(fd), peer_(std::move(peer)) {
  net::make_nonblocking(fd_);
  net::set_nodelay(fd_);
  if (peer_.empty()) peer_ = peer_of(fd_);
}

Connection::~Connection() { close(); }

void Connection::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void Connection::set_max_payload(std::size_t n) { parser_.set_max_payload(n); }

std::uint32_t Connection::next_seq() {
  if (++seq_ == 0) seq_ = 1;
  return seq_;
}

std::error_code Connection::fail(std::error_code ec, std::string detail) {
  detail_ = std::move(detail);
  close();
  return ec;
}

// Bytes that are no frame of ours cannot be skipped: where the next frame would start is
// unknown. The peer is told why in an error frame before the close, with seq 0 (its own
// seq was never read), in whatever the socket takes at once. What it sent after is
// drained first, so the close does not reset the connection and lose that frame.
std::error_code Connection::refuse(std::error_code ec, std::string detail) {
  Frame why;
  why.flags = kString | kReply | kError;
  why.payload = describe_error(ec, peer_, detail);
  encode(why, out_);
  char buf[65536];
  for (std::size_t drained = 0; drained < kReadCapPerCall;) {
    ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
    if (n <= 0) break;
    drained += static_cast<std::size_t>(n);
  }
  if (!on_writable() && queued() == 0) ::shutdown(fd_, SHUT_WR);
  return fail(ec, std::move(detail));
}

std::string Connection::describe(std::error_code ec) const { return describe_error(ec, peer_, detail_); }

std::error_code Connection::send(const Frame& f) {
  bool was_idle = queued() == 0;
  if (auto ec = queue(f)) return ec;
  // With output already queued the socket is full; the loop will call on_writable().
  return was_idle ? on_writable() : std::error_code{};
}

std::error_code Connection::queue(const Frame& f) {
  if (closed()) {
    detail_.clear();
    return errc::connection_closed;
  }
  if (f.payload.size() > max_payload()) {
    detail_ = std::to_string(f.payload.size()) + " > " + std::to_string(max_payload()) +
              " bytes (not sent)";
    return errc::send_too_large;
  }
  std::size_t size = kHeaderSize + f.payload.size();
  if (queued() + size > output_limit_)
    return fail(errc::output_buffer_full, std::to_string(queued()) + " bytes queued, limit " +
                                              std::to_string(output_limit_));
  encode(f, out_);
  return {};
}

std::error_code Connection::on_writable() {
  while (fd_ >= 0 && out_pos_ < out_.size()) {
    ssize_t n = ::send(fd_, out_.data() + out_pos_, out_.size() - out_pos_, MSG_NOSIGNAL);
    if (n >= 0) {
      out_pos_ += static_cast<std::size_t>(n);
      continue;
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) break;
    return fail(errc::write_failed, std::strerror(errno));
  }
  if (fd_ < 0) return errc::connection_closed;
  if (out_pos_ == out_.size()) {
    out_.clear();
    out_pos_ = 0;
  } else if (out_pos_ > 65536 && out_pos_ * 2 > out_.size()) {
    out_.erase(0, out_pos_);
    out_pos_ = 0;
  }
  return {};
}

std::error_code Connection::on_readable(std::vector<Frame>& out) {
  if (closed()) {
    detail_.clear();
    return errc::connection_closed;
  }
  if (deferred_) return refuse(std::exchange(deferred_, {}), detail_);
  const std::size_t delivered = out.size();
  char buf[65536];
  std::size_t total = 0;
  while (total < kReadCapPerCall) {
    ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n > 0) {
      total += static_cast<std::size_t>(n);
      std::size_t before = out.size();
      if (auto ec = parser_.feed(buf, static_cast<std::size_t>(n), out)) {
        if (out.size() == delivered) return refuse(ec, parser_.error_detail());
        // Whole frames came before the bad bytes: they are handed over now and can still be
        // answered. The error, and the close, come with the next call, which the read side
        // shut down makes the next poll ask for at once.
        deferred_ = ec;
        detail_ = parser_.error_detail();
        partial_since_.reset();
        ::shutdown(fd_, SHUT_RD);
        return {};
      }
      // A completed frame restarts the clock for whatever follows it.
      if (parser_.buffered() == 0) partial_since_.reset();
      else if (out.size() != before || !partial_since_) partial_since_ = std::chrono::steady_clock::now();
      // A short read drained the socket: asking again would only say EAGAIN (a system call per
      // message). Every caller polls level-triggered, so bytes that arrive later are not missed.
      if (static_cast<std::size_t>(n) < sizeof buf) break;
      continue;
    }
    if (n == 0) {
      if (auto ec = parser_.finish()) return fail(ec, parser_.error_detail());
      return fail(errc::connection_closed, "end of stream");
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) break;
    return fail(errc::read_failed, std::strerror(errno));
  }
  return {};
}

// Polls once for input (and for output while some is queued), up to deadline.
std::error_code Connection::wait_io(std::chrono::steady_clock::time_point deadline,
                                    std::error_code on_timeout) {
  if (closed()) return errc::connection_closed;
  pollfd p{fd_, static_cast<short>(POLLIN | (wants_write() ? POLLOUT : 0)), 0};
  int n = poll(&p, 1, net::ms_until(deadline));
  if (n < 0 && errno == EINTR) return {};
  if (n < 0) return fail(errc::read_failed, std::strerror(errno));
  if (n == 0) {
    detail_.clear();
    return on_timeout;
  }
  if (p.revents & POLLOUT)
    if (auto ec = on_writable()) return ec;
  if (p.revents & (POLLIN | POLLHUP | POLLERR)) {
    scratch_.clear();
    auto ec = on_readable(scratch_);
    for (auto& f : scratch_) pending_.push_back(std::move(f));
    scratch_.clear();
    // Frames that arrived before the peer closed are still worth handing over.
    if (ec) return ec;
  }
  return {};
}

std::error_code Connection::flush(std::chrono::milliseconds timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  while (wants_write()) {
    if (auto ec = wait_io(deadline, errc::flush_timeout)) return ec;
  }
  return closed() ? errc::connection_closed : std::error_code{};
}

std::error_code Connection::receive(Frame& out, std::chrono::milliseconds timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  std::error_code ec;
  while (pending_.empty() && !ec) ec = wait_io(deadline, errc::receive_timeout);
  if (pending_.empty()) return ec;
  out = std::move(pending_.front());
  pending_.pop_front();
  return {};
}

std::error_code Connection::await_reply(std::uint32_t seq, Frame& reply,
                                        std::chrono::milliseconds timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  std::size_t checked = 0;  // pending frames already looked at
  std::error_code err;
  for (;;) {
    for (; checked < pending_.size(); ++checked) {
      Frame& f = pending_[checked];
      if (f.has(kReply) && f.seq == seq) {
        reply = std::move(f);
        pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(checked));
        return {};
      }
    }
    // Checked after the scan: the peer may have sent the reply just before closing.
    if (err) return err;
    err = wait_io(deadline, errc::reply_timeout);
    if (err == errc::reply_timeout) detail_ = "seq " + std::to_string(seq) + " unanswered";
  }
}

std::error_code Connection::request(Frame f, Frame& reply, std::chrono::milliseconds timeout) {
  f.flags |= kReplyExpected;
  if (f.seq == 0) f.seq = next_seq();
  if (auto ec = send(f)) return ec;
  return await_reply(f.seq, reply, timeout);
}

}  // namespace appcom
