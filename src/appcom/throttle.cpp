#include "appcom/throttle.hpp"

namespace appcom {

bool Throttle::pass(Clock::time_point now) {
  if (now - window_ >= std::chrono::seconds{1}) {
    window_ = now;
    passed_ = 0;
  }
  if (passed_ < per_second_) {
    ++passed_;
    return true;
  }
  ++held_;
  return false;
}

std::size_t Throttle::take_held() {
  std::size_t n = held_;
  held_ = 0;
  return n;
}

}  // namespace appcom
