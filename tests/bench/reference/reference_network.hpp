// A naive skill network: a direct transcription of the thesis-semantics
// formulas (algorithm.md A and B, all weights 1, no follower links) that
// rescans every skill for every count and every link it needs. It is the
// baseline the benchmarks compare the library with, and a second opinion
// on what the library computes.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "asn/network/network.hpp"

namespace asn::bench {

class ReferenceNetwork {
 public:
  struct Skill {
    std::string name;
    asn::net::PvList c, a, d;  // repeated entries dropped
    double activation = 0.0;
    bool executable = false;
    bool executing = false;
    int max_invocations = 3;
    int cur = 0;
  };

  void register_sensor(const std::string& p, const std::string& v);
  void update_sensor(const std::string& p, const std::string& v) { register_sensor(p, v); }
  void register_goal(const std::string& p, const std::string& v);
  void register_skill(const asn::net::SkillSpec& spec);
  // Returns the selected skill's name, empty when none.
  std::string step();
  void complete(const std::string& name);

  const std::vector<Skill>& skills() const { return skills_; }
  double threshold() const { return threshold_; }

 private:
  bool is_true(const asn::net::PvPair& pv) const;
  // #C(p), #A(p), #D(p): entries naming p on every skill's list `which`.
  std::size_t count_on(int which, const std::string& p) const;
  // Skills with exactly pv on list `which`.
  std::size_t count_exact(int which, const asn::net::PvPair& pv) const;
  const asn::net::PvList& list(const Skill& s, int which) const;

  std::map<std::string, std::string> measured_;  // proposition -> value
  std::vector<asn::net::PvPair> goals_;
  std::vector<Skill> skills_;
  double gamma_ = 70, phi_ = 20, delta_ = 50, pi_ = 20, theta_ = 45, theta_decay_ = 0.9;
  double threshold_ = 45;
  std::string last_selected_;
  int run_length_ = 0;
};

}  // namespace asn::bench
