// The networks the benchmarks step, as plain data, so the library and the
// naive reference are built from exactly the same registrations.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "asn/network/network.hpp"

namespace asn::bench {

struct NetworkSpec {
  std::vector<asn::net::PvPair> sensors;  // registration order
  std::vector<asn::net::PvPair> goals;
  std::vector<asn::net::SkillSpec> skills;
};

// The 8-skill Dude of the thesis' Take 1.
NetworkSpec dude_network();

// n skills over n propositions, 3 conditions, 2 adds and 1 delete each
// (lists of 3 / 2 / 1 entries per proposition on average), a sensor on every
// proposition (T or F at random), 3 goals.
NetworkSpec random_network(int n, unsigned seed);
asn::net::SkillSpec random_skill(std::mt19937& rng, int props, const std::string& name);

void build(asn::net::Network& net, const NetworkSpec& spec);

}  // namespace asn::bench
