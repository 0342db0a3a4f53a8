// A naive skill network: a direct transcription of algorithm.md (both
// semantics, weights, follower links, disabled skills, every event) that
// rescans every skill for every count and every link it needs. It is the
// baseline the benchmarks compare the library with, and the second opinion
// the network tests check the library against.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "asn/network/network.hpp"

namespace asn::bench {

class ReferenceNetwork {
 public:
  struct Skill {
    std::string name;
    asn::net::PvList c, a, d;  // repeated entries dropped
    double activation = 0.0;
    double weight = 1.0;
    bool executable = false;
    bool executing = false;
    bool disabled = false;
    int max_invocations = 3;
    int cur = 0;
    std::vector<std::pair<std::string, double>> followers;  // to, weight
  };

  // Parameters by their registry names: gamma phi delta pi theta theta-decay.
  void set(const std::string& name, double value);
  void set_effects(bool effects) { effects_ = effects; }

  void register_sensor(const std::string& p, const std::string& v);
  void update_sensor(const std::string& p, const std::string& v) { register_sensor(p, v); }
  void amputate_sensor(const std::string& p);
  void set_sensor_weight(const std::string& p, double w) { sensor_weight_[p] = w; }
  void register_goal(const std::string& p, const std::string& v);
  void remove_goal(const std::string& p, const std::string& v);
  void set_goal_weight(const std::string& p, const std::string& v, double w);
  void register_skill(const asn::net::SkillSpec& spec);
  void amputate(const std::string& name);
  void set_disabled(const std::string& name, bool disabled) { find(name)->disabled = disabled; }
  void set_skill_weight(const std::string& name, double w) { find(name)->weight = w; }
  void add_follower(const std::string& from, const std::string& to, double w);

  // Returns the selected skill's name, empty when none.
  std::string step();
  void complete(const std::string& name);

  const std::vector<Skill>& skills() const { return skills_; }
  double threshold() const { return threshold_; }
  bool decayed() const { return decayed_; }
  // Decisions of the last step that a difference of rounding could turn:
  // a selection, a threshold test or Maes' exception decided by less than
  // 1e-9 (relative). Two correct implementations may then part ways.
  int close_calls() const { return close_calls_; }

 private:
  struct Goal {
    asn::net::PvPair pv;
    double weight = 1.0;
  };
  Skill* find(const std::string& name);
  bool is_true(const asn::net::PvPair& pv) const;
  double sensor_weight(const std::string& p) const;
  const asn::net::PvList& list(const Skill& s, int which) const;
  // Thesis counts: #C(p), #A(p), #D(p), entries naming p on every skill's
  // list `which`; and the skills with exactly pv on list `which`.
  std::size_t count_on(int which, const std::string& p) const;
  std::size_t count_exact(int which, const asn::net::PvPair& pv) const;
  // Effects semantics: a skill's distinct add and delete entries, the
  // skills with an effect pv, with condition pv, with an effect undoing pv.
  asn::net::PvList effects(const Skill& s) const;
  bool has_effect(const Skill& s, const asn::net::PvPair& pv) const;
  bool undoes(const Skill& s, const asn::net::PvPair& pv) const;
  std::size_t achievers(const asn::net::PvPair& pv) const;
  std::size_t wanters(const asn::net::PvPair& pv) const;
  std::size_t undoers(const asn::net::PvPair& pv) const;
  void close(double x, double y);

  void spread_thesis(const std::vector<double>& a, std::vector<double>& in);
  void spread_effects(const std::vector<double>& a, std::vector<double>& in);

  std::map<std::string, std::string> measured_;  // proposition -> value
  std::map<std::string, double> sensor_weight_;
  std::vector<Goal> goals_;
  std::vector<Skill> skills_;
  bool effects_ = false;
  double gamma_ = 70, phi_ = 20, delta_ = 50, pi_ = 20, theta_ = 45, theta_decay_ = 0.9;
  double threshold_ = 45;
  bool decayed_ = false;
  int close_calls_ = 0;
  std::string last_selected_;
  int run_length_ = 0;
};

}  // namespace asn::bench
