// A small single-threaded poll(2) loop with timers, in the manner of Redis'
// ae.c. Handlers may watch, unwatch, cancel timers or stop the loop from
// inside any callback.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <utility>

namespace appcom {

class EventLoop {
 public:
  enum Mask { kReadable = 1, kWritable = 2 };
  using FdHandler = std::function<void(int fd, int mask)>;
  using TimerId = std::uint64_t;

  // Watching an fd again replaces its mask and handler.
  void watch(int fd, int mask, FdHandler handler);
  // Changes only the mask of a watched fd (e.g. add kWritable while output is queued).
  void set_mask(int fd, int mask);
  void unwatch(int fd);
  bool watching(int fd) const { return fds_.count(fd) != 0; }

  // Timers fire in deadline order; equal deadlines in the order they were set.
  TimerId after(std::chrono::milliseconds delay, std::function<void()> fn);
  TimerId every(std::chrono::milliseconds interval, std::function<void()> fn);
  void cancel(TimerId id);

  // Waits at most max_wait (less if a timer is due sooner), then runs ready
  // handlers and due timers once.
  void run_once(std::chrono::milliseconds max_wait);
  // Runs until stop() (called from a handler or timer).
  void run();
  void stop() { stopped_ = true; }
  // After a wait that ended with ready fds, the next wait first polls
  // without sleeping for up to `spin`: a peer in a conversation answers
  // within tens of microseconds, and waking a sleeping process costs about
  // as much on a virtual machine. 0 (the default): never spin.
  void set_spin(std::chrono::microseconds spin) { spin_ = spin; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Watch {
    int mask;
    FdHandler handler;
  };
  struct Timer {
    Clock::time_point deadline;
    std::chrono::milliseconds interval;  // zero for one-shot
    std::function<void()> fn;
  };
  void fire_timers();

  std::chrono::microseconds spin_{0};
  bool busy_ = false;  // the last wait ended with ready fds
  std::map<int, std::shared_ptr<Watch>> fds_;
  std::map<TimerId, Timer> timers_;
  std::set<std::pair<Clock::time_point, TimerId>> order_;
  TimerId next_timer_ = 1;
  bool stopped_ = false;
};

}  // namespace appcom
