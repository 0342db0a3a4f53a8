#include <unistd.h>

#include <catch2/catch.hpp>
#include <vector>

#include "appcom/event_loop.hpp"

using appcom::EventLoop;
using namespace std::chrono_literals;

namespace {

struct Pipe {
  int r = -1, w = -1;
  Pipe() {
    int fds[2];
    REQUIRE(pipe(fds) == 0);
    r = fds[0];
    w = fds[1];
  }
  ~Pipe() {
    if (r >= 0) ::close(r);
    if (w >= 0) ::close(w);
  }
  void poke() { REQUIRE(::write(w, "x", 1) == 1); }
};

}  // namespace

TEST_CASE("event loop: timers fire in deadline order, ties in the order set") {
  EventLoop loop;
  std::vector<int> order;
  loop.after(30ms, [&] { order.push_back(30); loop.stop(); });
  loop.after(10ms, [&] { order.push_back(10); });
  loop.after(20ms, [&] { order.push_back(20); });
  loop.after(0ms, [&] { order.push_back(1); });
  loop.after(0ms, [&] { order.push_back(2); });
  loop.run();
  REQUIRE(order == std::vector<int>{1, 2, 10, 20, 30});
}

TEST_CASE("event loop: a cancelled timer never fires") {
  EventLoop loop;
  std::vector<int> order;
  auto a = loop.after(5ms, [&] { order.push_back(1); });
  auto b = loop.after(10ms, [&] { order.push_back(2); });
  loop.after(1ms, [&] { loop.cancel(b); });  // cancelled from inside another timer
  loop.after(20ms, [&] { loop.stop(); });
  loop.cancel(a);
  loop.run();
  REQUIRE(order.empty());
}

TEST_CASE("event loop: a repeating timer repeats until it cancels itself") {
  EventLoop loop;
  int n = 0;
  EventLoop::TimerId id = 0;
  id = loop.every(1ms, [&] {
    if (++n == 5) loop.cancel(id);
  });
  loop.after(50ms, [&] { loop.stop(); });
  loop.run();
  REQUIRE(n == 5);
}

TEST_CASE("event loop: readable handlers run, unwatch from inside a callback is safe") {
  EventLoop loop;
  Pipe a, b;
  a.poke();
  b.poke();
  int a_calls = 0, b_calls = 0;
  // Whichever runs first unwatches both: the other must not run this round.
  auto handler = [&](int fd, int mask) {
    REQUIRE(mask == EventLoop::kReadable);
    (fd == a.r ? a_calls : b_calls)++;
    loop.unwatch(a.r);
    loop.unwatch(b.r);
  };
  loop.watch(a.r, EventLoop::kReadable, handler);
  loop.watch(b.r, EventLoop::kReadable, handler);
  loop.run_once(1000ms);
  REQUIRE(a_calls + b_calls == 1);
  REQUIRE(!loop.watching(a.r));
  loop.run_once(0ms);
  REQUIRE(a_calls + b_calls == 1);
}

TEST_CASE("event loop: re-watching changes the mask and the handler") {
  EventLoop loop;
  Pipe p;
  int writable = 0, readable = 0;
  loop.watch(p.w, EventLoop::kWritable, [&](int, int mask) {
    REQUIRE(mask == EventLoop::kWritable);
    ++writable;
  });
  loop.run_once(1000ms);
  REQUIRE(writable == 1);
  loop.set_mask(p.w, 0);  // nothing to wait for
  loop.run_once(0ms);
  REQUIRE(writable == 1);
  p.poke();
  loop.watch(p.r, EventLoop::kReadable, [&](int, int) { ++readable; });
  loop.watch(p.w, EventLoop::kWritable, [&](int, int) { loop.unwatch(p.w); });
  loop.run_once(1000ms);
  REQUIRE(readable == 1);
  REQUIRE(writable == 1);
  REQUIRE(!loop.watching(p.w));
}

TEST_CASE("event loop: a spinning loop still serves every fd and timer, and goes idle") {
  EventLoop loop;
  loop.set_spin(200us);
  Pipe a, b;
  std::vector<char> got;
  auto reader = [&](int fd, int) {
    char c;
    REQUIRE(::read(fd, &c, 1) == 1);
    got.push_back(fd == a.r ? 'a' : 'b');
  };
  loop.watch(a.r, EventLoop::kReadable, reader);
  loop.watch(b.r, EventLoop::kReadable, reader);
  a.poke();
  loop.run_once(1000ms);  // ends with a ready fd: the next wait spins first
  REQUIRE(got == std::vector<char>{'a'});
  b.poke();  // ready while the loop spins
  loop.run_once(1000ms);
  REQUIRE(got == std::vector<char>{'a', 'b'});
  // Nothing comes: the spin gives up and the wait ends with the timer
  // (before its max_wait), which fires.
  bool fired = false;
  loop.after(20ms, [&] { fired = true; });
  while (!fired) loop.run_once(1000ms);
  CHECK(got.size() == 2);
  // Idle now: a zero wait returns at once, a readable fd is still served.
  loop.run_once(0ms);
  a.poke();
  loop.run_once(1000ms);
  REQUIRE(got == std::vector<char>{'a', 'b', 'a'});
}
