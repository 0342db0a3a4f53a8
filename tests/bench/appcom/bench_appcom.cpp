// bench-appcom: one-way throughput and round-trip latency of appcom over
// loopback. Two threads in one process, each with its own connection end and
// its own loop: the echo side runs an appcom EventLoop, the measuring side
// drives its connection directly. Prints figures; asserts nothing.
#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "../command_line.hpp"
#include "appcom/connection.hpp"
#include "appcom/errors.hpp"
#include "appcom/event_loop.hpp"
#include "appcom/listener.hpp"

using namespace appcom;
using Clock = std::chrono::steady_clock;

namespace {

[[noreturn]] void die(const std::string& what) {
  std::fprintf(stderr, "bench-appcom: %s\n", what.c_str());
  std::exit(1);
}

// The echo side: answers requests, and answers the last of a one-way burst
// (marked kBlocking) so the sender knows when all of it has arrived.
void echo_side(Connection& c) {
  EventLoop loop;
  std::vector<Frame> in;
  loop.watch(c.fd(), EventLoop::kReadable, [&](int fd, int mask) {
    if ((mask & EventLoop::kWritable) && c.on_writable()) return loop.stop();
    if (mask & EventLoop::kReadable) {
      in.clear();
      auto ec = c.on_readable(in);
      for (auto& f : in)
        if (f.has(kReplyExpected) && c.send(make_reply(f, f.has(kBlocking) ? std::string() : f.payload)))
          return loop.stop();
      if (ec) return loop.stop();
    }
    loop.set_mask(fd, EventLoop::kReadable | (c.wants_write() ? EventLoop::kWritable : 0));
  });
  loop.run();
}

double one_way(Connection& c, std::size_t payload, std::uint32_t count, bool burst) {
  Frame f;
  f.flags = kNonBlocking;
  f.payload.assign(payload, 'x');
  auto start = Clock::now();
  for (std::uint32_t i = 0; i < count; ++i) {
    f.seq = i + 1;
    if (i + 1 == count) f.flags = kBlocking | kReplyExpected;  // the end marker
    if (auto ec = burst ? c.queue(f) : c.send(f)) die(c.describe(ec));
    // Write in bursts of about 64 KiB; keep the queue short.
    if (c.queued() >= (64u << 10) || i + 1 == count) {
      if (auto ec = c.on_writable()) die(c.describe(ec));
    }
    while (c.queued() > (256u << 10)) {
      pollfd p{c.fd(), POLLOUT, 0};
      poll(&p, 1, 1000);
      if (auto ec = c.on_writable()) die(c.describe(ec));
    }
  }
  Frame done;
  if (auto ec = c.await_reply(count, done, std::chrono::seconds(60))) die(c.describe(ec));
  double secs = std::chrono::duration<double>(Clock::now() - start).count();
  return count / secs;
}

void round_trips(Connection& c, std::size_t payload, int count, double& median_us, double& p99_us) {
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(count));
  Frame q;
  q.flags = kString;
  q.payload.assign(payload, 'y');
  for (int i = 0; i < count; ++i) {
    Frame reply;
    q.seq = 0;
    auto t0 = Clock::now();
    if (auto ec = c.request(q, reply, std::chrono::seconds(10))) die(c.describe(ec));
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    if (reply.payload.size() != payload) die("reply of the wrong size");
  }
  std::sort(us.begin(), us.end());
  median_us = us[us.size() / 2];
  p99_us = us[us.size() * 99 / 100];
}

}  // namespace

int main(int argc, char** argv) {
  asn::bench::command_line(argc, argv, "bench-appcom", "One-way throughput and round-trip latency of appcom over loopback, two threads with\nconnections of their own. Prints figures, asserts nothing.");
  std::error_code ec;
  std::string why;
  auto l = Listener::listen("127.0.0.1", 0, ec, &why);
  if (!l) die(why);
  auto client = Connection::connect("127.0.0.1", l->port(), std::chrono::seconds(5), ec, &why);
  if (!client) die(why);
  pollfd p{l->fd(), POLLIN, 0};
  poll(&p, 1, 5000);
  auto server = l->accept(ec);
  if (!server) die("accept failed");
  std::thread echo([&] { echo_side(*server); });

  std::printf("appcom over loopback, two threads with their own loops; one-way sends use queue() in 64 KiB bursts (%u cores)\n",
              std::thread::hardware_concurrency());
  struct Case {
    std::size_t payload;
    std::uint32_t messages;
    int trips;
  } cases[] = {{64, 2000000, 20000}, {4096, 300000, 20000}};
  for (auto& k : cases) {
    double each = one_way(*client, k.payload, k.messages / 4, false);
    double rate = one_way(*client, k.payload, k.messages, true);
    double med, p99;
    round_trips(*client, k.payload, k.trips, med, p99);
    std::printf("payload %5zu B: one-way %10.0f msg/s (%7.1f MB/s) with queue(), %9.0f msg/s with send() each;"
                " round trip median %6.1f us, p99 %7.1f us\n",
                k.payload, rate, rate * static_cast<double>(k.payload + kHeaderSize) / 1e6, each, med, p99);
  }
  client->close();
  echo.join();
  return 0;
}
