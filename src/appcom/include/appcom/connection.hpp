// A framed TCP connection over a non-blocking socket. It runs no thread and
// owns no loop: whoever owns the loop (EventLoop in the daemons, Tcl's
// notifier in asna) watches fd() and calls on_readable() / on_writable(),
// asking wants_write() whether output is queued. The blocking helpers at the
// end poll the socket themselves, for clients and tests.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "appcom/frame.hpp"
#include "appcom/parser.hpp"

namespace appcom {

inline constexpr std::size_t kDefaultOutputLimit = std::size_t{64} << 20;  // 64 MiB
inline constexpr std::size_t kReadCapPerCall = 256 * 1024;  // fairness between connections

class Connection {
 public:
  // Resolves host (getaddrinfo, IPv4 and IPv6) and connects within timeout,
  // trying each address in turn. Errors: unknown_host, no_stream_socket,
  // connect_failed, connect_timeout. If why is given it receives the full
  // message, e.g. "appcom: cannot connect to 127.0.0.1:1: Connection refused".
  static std::unique_ptr<Connection> connect(const std::string& host, std::uint16_t port,
                                             std::chrono::milliseconds timeout,
                                             std::error_code& ec, std::string* why = nullptr);

  // Takes ownership of a connected socket (made non-blocking, TCP_NODELAY).
  // peer names it in messages; empty means "ask the socket".
  explicit Connection(int fd, std::string peer = {});
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  int fd() const { return fd_; }
  const std::string& peer() const { return peer_; }

  void set_max_payload(std::size_t n);          // both directions; default 1 MiB
  std::size_t max_payload() const { return parser_.max_payload(); }
  void set_output_limit(std::size_t n) { output_limit_ = n; }  // queued bytes
  std::size_t queued() const { return out_.size() - out_pos_; }

  // 1, 2, 3, ... skipping 0 (which means "no correlation") on wrap-around.
  std::uint32_t next_seq();

  // Queues the frame and writes what the socket takes now; never blocks.
  // data_too_large if the payload exceeds max_payload() (nothing is sent,
  // the connection stays open). output_buffer_full if the queue would pass
  // the output limit, and write_failed if the peer is gone: both close the
  // connection, since a stream with a hole in it is no use to anyone.
  std::error_code send(const Frame& f);
  // Like send() but only queues: for bursts, so many frames leave in one
  // write when the loop next calls on_writable() (or flush()). Same errors.
  std::error_code queue(const Frame& f);

  bool wants_write() const { return fd_ >= 0 && queued() > 0; }
  // Writes queued output until the socket would block.
  std::error_code on_writable();

  // Reads what is available (at most kReadCapPerCall bytes per call) and
  // appends complete frames to out. Returns connection_closed at a clean EOF,
  // truncated_frame at EOF mid-frame, or the parser's error; each closes the
  // connection after the frames before it are appended. A parser error is
  // also sent to the peer first, as an error frame with seq 0. A parser error after
  // whole frames of the same call is returned by the next call instead, so
  // the owner can still answer them (the read side is shut down meanwhile).
  std::error_code on_readable(std::vector<Frame>& out);

  // Blocking helpers. request() sets kReplyExpected and a fresh seq (if f.seq
  // is 0), sends, and waits for the kReply frame with that seq. Frames that
  // arrive meanwhile are appended to pending(), so their handlers still see
  // them. A reply with kError is still a reply: check reply.has(kError).
  std::error_code request(Frame f, Frame& reply, std::chrono::milliseconds timeout);
  // Waits for the reply to an already sent request with this seq (looking in
  // pending() first), so several requests can be outstanding at once.
  std::error_code await_reply(std::uint32_t seq, Frame& reply, std::chrono::milliseconds timeout);
  // Next frame: the oldest pending one, else the next to arrive.
  std::error_code receive(Frame& out, std::chrono::milliseconds timeout);
  // Blocks until all queued output is written.
  std::error_code flush(std::chrono::milliseconds timeout);
  std::deque<Frame>& pending() { return pending_; }

  // The full message for an error this connection returned, naming the peer
  // and the detail of the last failure, e.g.
  // "appcom: frame from 127.0.0.1:5123 too large: 9999999 > 1048576 bytes".
  std::string describe(std::error_code ec) const;

  void close();
  bool closed() const { return fd_ < 0; }

  // When the frame now half-read began to arrive; nullopt between frames.
  // A peer that stays mid-frame for long (a slow-loris) can be told apart
  // from one that is merely idle, which is allowed.
  std::optional<std::chrono::steady_clock::time_point> mid_frame_since() const { return partial_since_; }

 private:
  std::error_code fail(std::error_code ec, std::string detail);
  std::error_code refuse(std::error_code ec, std::string detail);
  std::error_code wait_io(std::chrono::steady_clock::time_point deadline, std::error_code on_timeout);

  int fd_;
  std::string peer_;
  Parser parser_;
  std::string out_;
  std::size_t out_pos_ = 0;
  std::size_t output_limit_ = kDefaultOutputLimit;
  std::uint32_t seq_ = 0;
  std::deque<Frame> pending_;
  std::vector<Frame> scratch_;
  std::string detail_;
  std::error_code deferred_;  // a parser error held back for the next on_readable()
  std::optional<std::chrono::steady_clock::time_point> partial_since_;
};

}  // namespace appcom
