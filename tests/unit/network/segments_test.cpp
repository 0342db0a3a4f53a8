// The packed store behind the network's lists: against a plain
// vector-of-vectors model, through growth, swap-removal and compaction.
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "segments.hpp"

using asn::net::Segments;

namespace {

void same(const Segments<int>& s, const std::vector<std::vector<int>>& model) {
  REQUIRE(s.count() == model.size());
  for (std::uint32_t i = 0; i < model.size(); ++i) {
    auto got = s.at(i);
    REQUIRE(std::vector<int>(got.begin(), got.end()) == model[i]);
    REQUIRE(s.size(i) == model[i].size());
  }
}

}  // namespace

TEST_CASE("segments: pushes, pops and removals keep every segment's contents") {
  for (bool growable : {true, false}) {
    INFO("growable " << growable);
    std::mt19937 rng(42);
    Segments<int> s(growable);
    std::vector<std::vector<int>> model;
    int next = 0;
    for (int round = 0; round < 20000; ++round) {
      const unsigned what = rng() % 10;
      if (model.empty() || what == 0) {
        std::vector<int> items(rng() % 4);
        for (int& v : items) v = next++;
        s.add(items);
        model.push_back(items);
      } else if (what == 1 && model.size() > 1) {
        const std::uint32_t hole = rng() % model.size();
        s.remove(hole);
        model[hole] = model.back();
        model.pop_back();
      } else if (what == 2) {
        const std::uint32_t i = rng() % model.size();
        if (!model[i].empty()) {
          // Swap-remove a random element, as the network unhooks an entry.
          const std::size_t k = rng() % model[i].size();
          auto span = s.at(i);
          span[k] = span[span.size() - 1];
          s.pop(i);
          model[i][k] = model[i].back();
          model[i].pop_back();
        }
      } else {
        const std::uint32_t i = rng() % model.size();
        s.push(i, next);
        model[i].push_back(next++);
      }
      if (round % 1000 == 0) same(s, model);
    }
    same(s, model);
  }
}

TEST_CASE("segments: the room a moved or removed segment leaves is reclaimed") {
  Segments<int> s(true);
  for (int i = 0; i < 100; ++i) s.add(std::vector<int>{});
  // Growing every segment one element at a time moves each one many times.
  for (int v = 0; v < 100 * 1000; ++v) s.push(static_cast<std::uint32_t>(v % 100), v);
  const std::size_t live = 100 * 1000 * sizeof(int);
  // Dead room never exceeds half the store, the spare room a quarter of a
  // segment: the store stays within a small multiple of what it holds.
  CHECK(s.bytes() < 4 * live);
  for (std::uint32_t i = 0; i < 100; ++i) {
    auto got = s.at(i);
    REQUIRE(got.size() == 1000);
    for (std::size_t k = 0; k < got.size(); ++k) REQUIRE(got[k] == static_cast<int>(k * 100 + i));
  }
  // Removing all but one segment leaves a store about that segment's size.
  while (s.count() > 1) s.remove(static_cast<std::uint32_t>(s.count() - 2));
  CHECK(s.at(0).size() == 1000);
  CHECK(s.at(0)[999] == 99999);  // the last segment filled every hole
  CHECK(s.bytes() < 16 * 1000 * sizeof(int));
}
