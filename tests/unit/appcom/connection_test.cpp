// Connections over real loopback sockets.
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "appcom/errors.hpp"
#include "appcom/event_loop.hpp"
#include "loopback.hpp"

using namespace appcom;
using namespace std::chrono_literals;

namespace {

void send_raw(Connection& c, const std::string& bytes) {
  REQUIRE(::send(c.fd(), bytes.data(), bytes.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(bytes.size()));
}

Frame text(std::string s, std::uint32_t src = 0, std::uint32_t dst = 0) {
  Frame f;
  f.flags = kString | kNonBlocking;
  f.source = src;
  f.destination = dst;
  f.payload = std::move(s);
  return f;
}

}  // namespace

TEST_CASE("connection: frames and tags cross a real socket intact") {
  auto lb = make_loopback();
  for (std::uint32_t i = 0; i < 64; ++i) {
    Frame f = text("message " + std::to_string(i), i, 1000 + i);
    f.flags = static_cast<std::uint8_t>(i % 64);
    f.seq = lb.client->next_seq();
    REQUIRE(!lb.client->send(f));
  }
  REQUIRE(!lb.client->flush(5s));
  for (std::uint32_t i = 0; i < 64; ++i) {
    Frame got;
    REQUIRE(!lb.server->receive(got, 5s));
    REQUIRE(got.flags == i % 64);
    REQUIRE(got.source == i);
    REQUIRE(got.destination == 1000 + i);
    REQUIRE(got.seq == i + 1);
    REQUIRE(got.payload == "message " + std::to_string(i));
  }
}

TEST_CASE("connection: queue() holds frames until the output is flushed") {
  auto lb = make_loopback();
  for (int i = 0; i < 3; ++i) REQUIRE(!lb.client->queue(text("burst " + std::to_string(i))));
  REQUIRE(lb.client->wants_write());
  REQUIRE(lb.client->queued() == 3 * (kHeaderSize + 7));
  Frame f;
  REQUIRE(lb.server->receive(f, 50ms) == errc::receive_timeout);
  REQUIRE(!lb.client->flush(5s));
  REQUIRE(!lb.client->wants_write());
  for (int i = 0; i < 3; ++i) {
    REQUIRE(!lb.server->receive(f, 5s));
    REQUIRE(f.payload == "burst " + std::to_string(i));
  }
}

TEST_CASE("connection: sequence numbers skip zero") {
  auto lb = make_loopback();
  REQUIRE(lb.client->next_seq() == 1);
  REQUIRE(lb.client->next_seq() == 2);
}

TEST_CASE("connection: an oversized frame from the peer closes it with a clear message") {
  auto lb = make_loopback();
  std::string good;
  encode(text("before"), good);
  std::string bad("\x41\x43\x01\x00", 4);
  bad += std::string("\x00\x98\x96\x7f", 4);  // 9999999
  bad += std::string(12, '\0');
  send_raw(*lb.client, good + bad);
  std::vector<Frame> got;
  auto ec = read_until_error(*lb.server, got);
  REQUIRE(ec == errc::data_too_large);
  REQUIRE(got.size() == 1);
  REQUIRE(got[0].payload == "before");
  REQUIRE(lb.server->closed());
  REQUIRE(lb.server->describe(ec) ==
          "appcom: frame from " + lb.server->peer() + " too large: 9999999 > 1048576 bytes");
  REQUIRE(lb.server->peer().rfind("127.0.0.1:", 0) == 0);
}

TEST_CASE("connection: garbage from the peer is a bad magic error") {
  auto lb = make_loopback();
  send_raw(*lb.client, "GET / HTTP/1.0\r\n\r\n");
  std::vector<Frame> got;
  auto ec = read_until_error(*lb.server, got);
  REQUIRE(ec == errc::bad_magic);
  REQUIRE(lb.server->describe(ec) == "appcom: stream from " + lb.server->peer() +
                                         " is not appcom (bad magic): first byte 0x47, expected 0x41");
}

TEST_CASE("connection: a peer sending what is no frame is told why before the close") {
  auto lb = make_loopback();
  std::string bad("\x41\x43\x01\x00", 4);
  bad += std::string("\x00\x98\x96\x7f", 4);  // 9999999
  bad += std::string(12, '\0');
  // Much of the refused payload follows: unread, it would make the close a reset.
  send_raw(*lb.client, bad + std::string(200000, 'p'));
  std::vector<Frame> got;
  REQUIRE(read_until_error(*lb.server, got) == errc::data_too_large);
  Frame why;
  REQUIRE(!lb.client->receive(why, 5s));
  CHECK(why.has(kReply));
  CHECK(why.has(kError));
  CHECK(why.seq == 0);
  CHECK(why.payload == "appcom: frame from " + lb.server->peer() + " too large: 9999999 > 1048576 bytes");
  REQUIRE(lb.client->receive(why, 5s) == errc::connection_closed);
}

TEST_CASE("connection: a peer that vanishes mid-frame gives truncated_frame") {
  auto lb = make_loopback();
  std::string s;
  encode(text("0123456789"), s);
  send_raw(*lb.client, s + s.substr(0, kHeaderSize + 4));
  lb.client->close();
  std::vector<Frame> got;
  auto ec = read_until_error(*lb.server, got);
  REQUIRE(ec == errc::truncated_frame);
  REQUIRE(got.size() == 1);
  REQUIRE(lb.server->describe(ec) == "appcom: frame from " + lb.server->peer() +
                                         " truncated at end of stream: stream ended after 4 of 10 payload bytes");
}

TEST_CASE("connection: a clean close is connection_closed, and later use says so") {
  auto lb = make_loopback();
  lb.client->close();
  std::vector<Frame> got;
  REQUIRE(read_until_error(*lb.server, got) == errc::connection_closed);
  REQUIRE(lb.server->send(text("x")) == errc::connection_closed);
  Frame f;
  REQUIRE(lb.server->receive(f, 10ms) == errc::connection_closed);
}

TEST_CASE("connection: a payload above the maximum is refused before sending") {
  auto lb = make_loopback();
  lb.client->set_max_payload(100);
  auto ec = lb.client->send(text(std::string(101, 'x')));
  REQUIRE(ec == errc::send_too_large);
  REQUIRE(!lb.client->closed());
  REQUIRE(lb.client->describe(ec) == "appcom: frame to " + lb.client->peer() + " too large: 101 > 100 bytes (not sent)");
  REQUIRE(!lb.client->send(text(std::string(100, 'x'))));
}

TEST_CASE("connection: a peer that never reads trips the output limit") {
  auto lb = make_loopback();
  lb.client->set_output_limit(1 << 20);
  Frame f = text(std::string(60000, 'z'));
  std::error_code ec;
  int sent = 0;
  while (!(ec = lb.client->send(f))) ++sent;
  REQUIRE(ec == errc::output_buffer_full);
  REQUIRE(sent > 16);  // the limit counts only what the kernel would not take
  REQUIRE(lb.client->closed());
  REQUIRE(lb.client->describe(ec).find(lb.client->peer() + " over the buffer limit") != std::string::npos);
}

TEST_CASE("connection: a slow reader neither blocks the sender's loop nor loses frames") {
  auto lb = make_loopback();
  EventLoop loop;
  const int total = 2000;
  const std::string body(4000, 'q');
  // Queue far more than the socket buffers hold: send() must return at once.
  for (int i = 0; i < total; ++i) {
    Frame f = text(body + std::to_string(i));
    f.seq = static_cast<std::uint32_t>(i + 1);
    REQUIRE(!lb.client->send(f));
  }
  REQUIRE(lb.client->wants_write());
  auto& sender = *lb.client;
  loop.watch(sender.fd(), EventLoop::kWritable, [&](int, int) {
    REQUIRE(!sender.on_writable());
    if (!sender.wants_write()) loop.set_mask(sender.fd(), 0);
  });
  int ticks_while_queued = 0;
  std::vector<Frame> got;
  // The reader takes one bounded bite per millisecond.
  loop.every(1ms, [&] {
    if (sender.wants_write()) ++ticks_while_queued;
    REQUIRE(!lb.server->on_readable(got));
    if (static_cast<int>(got.size()) == total) loop.stop();
  });
  loop.run();
  REQUIRE(ticks_while_queued > 1);
  REQUIRE(static_cast<int>(got.size()) == total);
  for (int i = 0; i < total; ++i) {
    REQUIRE(got[static_cast<std::size_t>(i)].seq == static_cast<std::uint32_t>(i + 1));
    REQUIRE(got[static_cast<std::size_t>(i)].payload == body + std::to_string(i));
  }
}

TEST_CASE("connection: replies correlate when answered out of order") {
  auto lb = make_loopback();
  auto& c = *lb.client;
  std::uint32_t seqs[3];
  for (int i = 0; i < 3; ++i) {
    Frame f = text("q" + std::to_string(i), 5, 6);
    f.flags |= kReplyExpected;
    f.seq = seqs[i] = c.next_seq();
    REQUIRE(!c.send(f));
  }
  Frame req[3];
  for (auto& r : req) REQUIRE(!lb.server->receive(r, 5s));
  for (auto& r : req) REQUIRE(r.has(kReplyExpected));
  // Answer 2, an unrelated notice, 0, then 1.
  REQUIRE(!lb.server->send(make_reply(req[2], "a2")));
  REQUIRE(!lb.server->send(text("notice", 6, 5)));
  REQUIRE(!lb.server->send(make_reply(req[0], "a0", true)));
  REQUIRE(!lb.server->send(make_reply(req[1], "a1")));

  Frame r;
  REQUIRE(!c.await_reply(seqs[1], r, 5s));
  REQUIRE(r.payload == "a1");
  REQUIRE(r.source == 6);
  REQUIRE(r.destination == 5);
  REQUIRE(c.pending().size() == 3);  // a2, the notice, a0: kept for their handlers
  REQUIRE(!c.await_reply(seqs[0], r, 5s));
  REQUIRE(r.payload == "a0");
  REQUIRE(r.has(kError));
  REQUIRE(!c.await_reply(seqs[2], r, 5s));
  REQUIRE(r.payload == "a2");
  REQUIRE(c.pending().size() == 1);
  REQUIRE(!c.receive(r, 5s));
  REQUIRE(r.payload == "notice");
  REQUIRE(c.pending().empty());
}

TEST_CASE("connection: request waits for its reply, silence is a reply timeout") {
  auto lb = make_loopback();
  Frame q = text("ping");
  Frame reply;
  auto ec = lb.client->request(q, reply, 50ms);
  REQUIRE(ec == errc::reply_timeout);
  REQUIRE(lb.client->describe(ec) == "appcom: no reply from " + lb.client->peer() + " in time: seq 1 unanswered");
  Frame seen;
  REQUIRE(!lb.server->receive(seen, 5s));
  REQUIRE(seen.has(kReplyExpected));
  REQUIRE(seen.seq == 1);
  // A late reply to seq 1 stays pending; the next request gets its own.
  REQUIRE(!lb.server->send(make_reply(seen, "late")));
  Frame q2 = text("ping2");
  q2.seq = 77;
  REQUIRE(!lb.client->send(q2));
  REQUIRE(!lb.server->receive(seen, 5s));
  REQUIRE(!lb.server->send(make_reply(seen, "pong2")));
  REQUIRE(!lb.client->await_reply(77, reply, 5s));
  REQUIRE(reply.payload == "pong2");
  REQUIRE(lb.client->pending().size() == 1);
  REQUIRE(lb.client->pending().front().payload == "late");
}

TEST_CASE("connection: a reply sent just before the peer closes still arrives") {
  auto lb = make_loopback();
  Frame q = text("last words?");
  q.flags |= kReplyExpected;
  q.seq = 9;
  REQUIRE(!lb.client->send(q));
  Frame seen;
  REQUIRE(!lb.server->receive(seen, 5s));
  REQUIRE(!lb.server->send(make_reply(seen, "goodbye")));
  REQUIRE(!lb.server->flush(5s));
  lb.server->close();
  Frame reply;
  REQUIRE(!lb.client->await_reply(9, reply, 5s));
  REQUIRE(reply.payload == "goodbye");
  REQUIRE(lb.client->await_reply(10, reply, 5s) == errc::connection_closed);
}

TEST_CASE("connection: connecting to a closed port is connect_failed") {
  std::uint16_t port;
  {
    std::error_code ec;
    auto l = Listener::listen("127.0.0.1", 0, ec);
    REQUIRE(l);
    port = l->port();
  }
  std::error_code ec;
  std::string why;
  auto c = Connection::connect("127.0.0.1", port, 5s, ec, &why);
  REQUIRE(!c);
  REQUIRE(ec == errc::connect_failed);
  REQUIRE(why == "appcom: cannot connect to 127.0.0.1:" + std::to_string(port) + ": Connection refused");
}

TEST_CASE("connection: an unknown host is unknown_host") {
  std::error_code ec;
  std::string why;
  auto c = Connection::connect("no-such-host.invalid", 9500, 5s, ec, &why);
  REQUIRE(!c);
  REQUIRE(ec == errc::unknown_host);
  REQUIRE(why.rfind("appcom: unknown host no-such-host.invalid:9500: ", 0) == 0);
}

TEST_CASE("listener: a busy port is bind_failed, nothing pending is no error") {
  std::error_code ec;
  auto l = Listener::listen("127.0.0.1", 0, ec);
  REQUIRE(l);
  REQUIRE(l->address() == "127.0.0.1:" + std::to_string(l->port()));
  REQUIRE(!l->accept(ec));
  REQUIRE(!ec);
  std::string why;
  auto again = Listener::listen("127.0.0.1", l->port(), ec, &why);
  REQUIRE(!again);
  REQUIRE(ec == errc::bind_failed);
  REQUIRE(why == "appcom: cannot bind 127.0.0.1:" + std::to_string(l->port()) + ": Address already in use");
}

TEST_CASE("listener: IPv4 always, IPv6 loopback where the machine has it") {
  auto v4 = make_loopback("127.0.0.1");
  REQUIRE(!v4.client->send(text("v4")));
  Frame f;
  REQUIRE(!v4.server->receive(f, 5s));
  REQUIRE(f.payload == "v4");

  std::error_code ec;
  auto probe = Listener::listen("::1", 0, ec);
  if (!probe) {
    WARN("no IPv6 loopback on this machine: the [::1] check is left out");
    return;
  }
  probe.reset();
  auto v6 = make_loopback("::1");
  REQUIRE(v6.server->peer().rfind("[::1]:", 0) == 0);
  REQUIRE(v6.listener->address() == "[::1]:" + std::to_string(v6.listener->port()));
  REQUIRE(!v6.client->send(text("v6")));
  REQUIRE(!v6.server->receive(f, 5s));
  REQUIRE(f.payload == "v6");
}
