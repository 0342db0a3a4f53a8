#include <catch2/catch.hpp>

#include "asn/dispatcher/tunables.hpp"

using namespace asn::reg;

TEST_CASE("tunables have sane defaults and refuse bad values") {
  Tunables t;
  std::string v, err;
  REQUIRE(get_tunable(t, "ping-interval", v));
  CHECK(v == "2");
  REQUIRE(get_tunable(t, "ping-timeout", v));
  CHECK(v == "10");
  REQUIRE(get_tunable(t, "ping-misses", v));
  CHECK(v == "3");
  CHECK(set_tunable(t, "lockstep", "on", err));
  CHECK(err.empty());
  CHECK(t.lockstep);
  CHECK(set_tunable(t, "ping-misses", "2.5", err));
  CHECK(err.find("ping-misses") != std::string::npos);
  CHECK(t.ping_misses == 3);
  err.clear();
  CHECK(set_tunable(t, "rate", "-1", err));
  CHECK(err.find("rate must be a number >= 0") != std::string::npos);
  CHECK_FALSE(set_tunable(t, "gamma", "1", err));
}

TEST_CASE("log-flow-limit: 10,000 by default, whole numbers from 0, refused otherwise") {
  Tunables t;
  std::string v, err;
  REQUIRE(get_tunable(t, "log-flow-limit", v));
  CHECK(v == "10000");
  CHECK(set_tunable(t, "log-flow-limit", "0", err));
  CHECK(err.empty());
  CHECK(t.log_flow_limit == 0);
  CHECK(set_tunable(t, "log-flow-limit", "250", err));
  REQUIRE(get_tunable(t, "log-flow-limit", v));
  CHECK(v == "250");
  for (const char* bad : {"-1", "2.5", "many", "1e10", ""}) {
    err.clear();
    CHECK(set_tunable(t, "log-flow-limit", bad, err));  // a tunable, but the value is refused
    CHECK(err.find("log-flow-limit must be") != std::string::npos);
    CHECK(t.log_flow_limit == 250);
  }
  bool listed = false;
  for (const char* const* n = tunable_names(); *n; ++n) listed = listed || std::string(*n) == "log-flow-limit";
  CHECK(listed);
}

TEST_CASE("threads: the machine's cores by default, 1 to 64, refused otherwise") {
  Tunables t;
  std::string v, err;
  REQUIRE(get_tunable(t, "threads", v));
  CHECK(v == std::to_string(default_threads()));
  CHECK(default_threads() >= 1);
  CHECK(default_threads() <= 64);
  CHECK(set_tunable(t, "threads", "2", err));
  CHECK(err.empty());
  CHECK(t.threads == 2);
  for (const char* bad : {"0", "-1", "1.5", "65", "some", ""}) {
    err.clear();
    CHECK(set_tunable(t, "threads", bad, err));
    CHECK(err.find("threads must be") != std::string::npos);
    CHECK(t.threads == 2);
  }
}

TEST_CASE("a paced step taken late keeps the schedule, one a period late or more starts it again") {
  using namespace std::chrono;
  const steady_clock::time_point t0{};
  const auto period = duration_cast<steady_clock::duration>(duration<double>(1.0 / 50));  // 20 ms
  // Woken 3 ms late: the next step is due a period after this one's due time, not after now.
  CHECK(step_taken(t0 + period, t0 + period + milliseconds(3), 50) == t0 + period);
  CHECK(step_taken(t0 + period, t0 + period, 50) == t0 + period);
  // Two periods behind (or spreading started long after the last step): from now, no burst.
  CHECK(step_taken(t0 + period, t0 + 3 * period, 50) == t0 + 3 * period);
  CHECK(step_taken(t0 + period, t0 + 2 * period, 50) == t0 + 2 * period);
  // As fast as possible: from now.
  CHECK(step_taken(t0, t0 + milliseconds(5), 0) == t0 + milliseconds(5));
}
