// The log throttle: so many lines a second, the rest counted for a summary.
#include <catch2/catch.hpp>

#include "appcom/throttle.hpp"

using namespace std::chrono_literals;
using Clock = appcom::Throttle::Clock;

TEST_CASE("a throttle passes so many events a second and counts the rest") {
  appcom::Throttle t(3);
  const Clock::time_point t0 = Clock::now();
  int passed = 0;
  for (int i = 0; i < 10; ++i) passed += t.pass(t0 + std::chrono::milliseconds(i));
  CHECK(passed == 3);
  CHECK_FALSE(t.summary_due(t0 + 500ms));
  CHECK(t.summary_due(t0 + 1s));
  CHECK(t.take_held() == 7);
  CHECK(t.take_held() == 0);
  CHECK_FALSE(t.summary_due(t0 + 2s));
  // A new second passes three again.
  CHECK(t.pass(t0 + 1100ms));
  CHECK(t.pass(t0 + 1200ms));
  CHECK(t.pass(t0 + 1300ms));
  CHECK_FALSE(t.pass(t0 + 1400ms));
  CHECK(t.take_held() == 1);
}

TEST_CASE("a throttle of one a second: the first event of each second, with the count before it") {
  appcom::Throttle t(1);
  const Clock::time_point t0 = Clock::now();
  CHECK(t.pass(t0));
  CHECK(t.take_held() == 0);
  CHECK_FALSE(t.pass(t0 + 10ms));
  CHECK_FALSE(t.pass(t0 + 20ms));
  CHECK(t.pass(t0 + 1s));
  CHECK(t.take_held() == 2);
}
