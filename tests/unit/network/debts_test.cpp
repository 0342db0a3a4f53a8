// A skill's debts to its conflicters, folded per conflicter: against a
// plain model (first-met order, the proposition first met through, the
// parts summed in the order added), for lists folded by scanning, through
// the per-slot index, and with nothing to fold.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "debts.hpp"

using asn::net::Debts;

namespace {

std::vector<Debts::Debt> model_fold(const std::vector<Debts::Debt>& added) {
  std::vector<Debts::Debt> out;
  for (const auto& d : added) {
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& o) { return o.slot == d.slot; });
    if (it == out.end()) out.push_back(d);
    else it->amount += d.amount;
  }
  return out;
}

}  // namespace

TEST_CASE("debts: folded per conflicter, in first-met order, whatever the list's length") {
  std::mt19937 rng(7);
  Debts debts;
  const std::uint32_t slots = 5000;
  debts.size_for(slots);
  // Lengths around the scan limit and far past it; slot ranges that make
  // repeats certain, rare, or collide only modulo 64.
  for (int round = 0; round < 3000; ++round) {
    const std::size_t len = rng() % (round % 3 == 0 ? 200 : 24);
    const std::uint32_t range = std::vector<std::uint32_t>{3, 40, slots}[rng() % 3];
    const bool same_mod_64 = rng() % 4 == 0;
    INFO("round " << round << " length " << len << " range " << range);
    debts.start();
    std::vector<Debts::Debt> added;
    for (std::size_t i = 0; i < len; ++i) {
      std::uint32_t slot = static_cast<std::uint32_t>(rng() % range);
      if (same_mod_64) slot = (slot * 64 + 5) % slots;  // every slot on one bit
      const Debts::Debt d{slot, static_cast<std::uint32_t>(rng() % 100),
                          std::ldexp(static_cast<double>(rng() % 1000 + 1), -static_cast<int>(rng() % 40))};
      added.push_back(d);
      debts.add(d.slot, d.via, d.amount);
    }
    const auto want = model_fold(added);
    const auto got = debts.fold();
    REQUIRE(got.size() == want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
      REQUIRE(got[i].slot == want[i].slot);
      REQUIRE(got[i].via == want[i].via);
      REQUIRE(got[i].amount == want[i].amount);  // the same additions in the same order
    }
  }
}

TEST_CASE("debts: a skill's debts start empty, however long the last one's were") {
  Debts debts;
  debts.size_for(100);
  debts.start();
  for (std::uint32_t i = 0; i < 50; ++i) debts.add(i % 20, 1, 1.0);
  REQUIRE(debts.fold().size() == 20);
  debts.start();
  REQUIRE(debts.fold().empty());
  debts.add(7, 3, 2.5);
  const auto one = debts.fold();
  REQUIRE(one.size() == 1);
  CHECK(one[0].slot == 7);
  CHECK(one[0].via == 3);
  CHECK(one[0].amount == 2.5);
}
