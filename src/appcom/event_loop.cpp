// The poll(2) loop. Each ready fd's handler is looked up again just before it
// runs, so a handler that unwatches (or closes and re-watches) another fd in
// the same round never sees a stale event.
#include "appcom/event_loop.hpp"

#include <poll.h>

#include <cerrno>
#include <climits>
#include <vector>

#include "appcom/poll_awake.hpp"

namespace appcom {

void EventLoop::watch(int fd, int mask, FdHandler handler) {
  fds_[fd] = std::make_shared<Watch>(Watch{mask, std::move(handler)});
}

void EventLoop::set_mask(int fd, int mask) {
  auto it = fds_.find(fd);
  if (it != fds_.end()) it->second->mask = mask;
}

void EventLoop::unwatch(int fd) { fds_.erase(fd); }

EventLoop::TimerId EventLoop::after(std::chrono::milliseconds delay, std::function<void()> fn) {
  TimerId id = next_timer_++;
  auto deadline = Clock::now() + delay;
  timers_[id] = Timer{deadline, std::chrono::milliseconds{0}, std::move(fn)};
  order_.insert({deadline, id});
  return id;
}

EventLoop::TimerId EventLoop::every(std::chrono::milliseconds interval, std::function<void()> fn) {
  // A zero interval would spin; one millisecond is the finest poll() waits.
  if (interval.count() < 1) interval = std::chrono::milliseconds{1};
  TimerId id = after(interval, std::move(fn));
  timers_[id].interval = interval;
  return id;
}

void EventLoop::cancel(TimerId id) {
  auto it = timers_.find(id);
  if (it == timers_.end()) return;
  order_.erase({it->second.deadline, id});
  timers_.erase(it);
}

void EventLoop::fire_timers() {
  auto now = Clock::now();
  // Only timers due now: a repeating timer rescheduled below waits for the next round.
  std::vector<TimerId> due;
  for (auto& [deadline, id] : order_) {
    if (deadline > now) break;
    due.push_back(id);
  }
  for (TimerId id : due) {
    auto it = timers_.find(id);
    if (it == timers_.end()) continue;  // cancelled by an earlier timer
    order_.erase({it->second.deadline, id});
    auto fn = it->second.fn;  // the timer may cancel itself while running
    if (it->second.interval.count() > 0) {
      auto next = it->second.deadline + it->second.interval;
      if (next <= now) next = now + it->second.interval;  // fell behind: do not burst
      it->second.deadline = next;
      order_.insert({next, id});
    } else {
      timers_.erase(it);
    }
    fn();
  }
}

void EventLoop::run_once(std::chrono::milliseconds max_wait) {
  auto wait = max_wait;
  if (!order_.empty()) {
    auto until = std::chrono::ceil<std::chrono::milliseconds>(order_.begin()->first - Clock::now());
    if (until < wait) wait = until;
  }
  if (wait.count() < 0) wait = std::chrono::milliseconds{0};
  int timeout = wait.count() > INT_MAX ? INT_MAX : static_cast<int>(wait.count());

  std::vector<pollfd> pfds;
  std::vector<std::shared_ptr<Watch>> watches;
  pfds.reserve(fds_.size());
  watches.reserve(fds_.size());
  for (auto& [fd, w] : fds_) {
    short ev = static_cast<short>(((w->mask & kReadable) ? POLLIN : 0) | ((w->mask & kWritable) ? POLLOUT : 0));
    if (ev == 0) continue;
    pfds.push_back({fd, ev, 0});
    watches.push_back(w);
  }
  const int n = poll_awake(pfds.data(), pfds.size(), busy_ ? spin_ : std::chrono::microseconds{0},
                          timeout);
  busy_ = n > 0;
  if (n > 0) {
    for (std::size_t i = 0; i < pfds.size(); ++i) {
      if (pfds[i].revents == 0) continue;
      auto it = fds_.find(pfds[i].fd);
      // Unwatched, or replaced by a new watch of a reused fd, since poll() returned.
      if (it == fds_.end() || it->second != watches[i]) continue;
      int mask = 0;
      // Errors and hang-ups read as readable: the read reports what happened.
      if (pfds[i].revents & (POLLIN | POLLHUP | POLLERR)) mask |= kReadable;
      if (pfds[i].revents & POLLOUT) mask |= kWritable;
      if (pfds[i].revents & POLLNVAL) mask |= kReadable;
      std::shared_ptr<Watch> keep = it->second;  // alive even if the handler unwatches itself
      keep->handler(pfds[i].fd, mask);
    }
  }
  fire_timers();
}

void EventLoop::run() {
  stopped_ = false;
  while (!stopped_) run_once(std::chrono::milliseconds{INT_MAX});
}

}  // namespace appcom
