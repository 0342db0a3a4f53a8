// At most so many log lines of one kind a second; the rest are counted, so
// one summary line can tell them. A flood of requests or connections then
// costs the log a few lines a second, not one line per request.
#pragma once

#include <chrono>
#include <cstddef>

namespace appcom {

class Throttle {
 public:
  using Clock = std::chrono::steady_clock;

  explicit Throttle(std::size_t per_second) : per_second_(per_second) {}

  // True when this event may have a line of its own; false when it is
  // only counted.
  bool pass(Clock::time_point now);
  // The events counted since the last call, and forgets them.
  std::size_t take_held();
  // Held events whose second is over: the moment for their summary line.
  bool summary_due(Clock::time_point now) const { return held_ > 0 && now - window_ >= std::chrono::seconds{1}; }
  std::size_t per_second() const { return per_second_; }

 private:
  std::size_t per_second_;
  std::size_t passed_ = 0;  // lines given in the current second
  std::size_t held_ = 0;    // events counted, not yet told
  Clock::time_point window_{};
};

}  // namespace appcom
