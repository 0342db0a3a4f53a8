// The skill network: sensors, goals and skills, the per-proposition lists
// that link them, and one time step of spreading activation and selection
// (algorithm.md). Pure: no I/O, no clock, no sockets. One caller thread; a
// large network's thesis step may use a second one (set_threads).
//
// Events (registrations, sensor values, completions, ...) are applied
// between steps, in the order called, and take effect from the next step.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "asn/network/observer.hpp"
#include "asn/network/params.hpp"
#include "asn/network/result.hpp"

namespace asn::net {

struct PvPair {
  std::string proposition;
  std::string value;
  bool operator==(const PvPair&) const = default;
};

using PvList = std::vector<PvPair>;

// What a skill registers with. A repeated entry within one list is dropped
// (the first kept). max_invocations unset = the network's default.
struct SkillSpec {
  std::string name;
  PvList condition;
  PvList add;
  PvList del;
  std::optional<int> max_invocations;
};

// A skill as the network holds it (queries).
struct SkillInfo {
  std::string name;
  PvList condition;
  PvList add;
  PvList del;
  double activation = 0.0;
  bool executable = false;  // as the sensors are now: the next step could select it
  bool executing = false;
  bool disabled = false;
  int max_invocations = 3;
  double weight = 1.0;
  std::vector<std::pair<std::string, double>> followers;  // to, weight
};

struct SensorInfo {
  std::string proposition;
  std::string value;
  double weight = 1.0;
};

struct GoalInfo {
  std::string proposition;
  std::string value;
  bool achieved = false;  // its sensor measures it now
  double weight = 1.0;
};

// What one step did.
struct StepResult {
  std::uint64_t step = 0;   // the number of the step just run (from 1)
  std::string selected;     // the skill told to execute; empty when none
  bool decayed = false;
  double threshold = 0.0;   // after the step's update
};

class Network {
 public:
  explicit Network(Params params = {});
  ~Network();
  Network(Network&&) noexcept;
  Network& operator=(Network&&) noexcept;
  Network(const Network&) = delete;
  Network& operator=(const Network&) = delete;

  // --- Observers (not owned; must outlive their attachment) -------------
  void add_observer(Observer* obs);
  void remove_observer(Observer* obs);

  // --- Sensors -----------------------------------------------------------
  // Registers a sensor for `proposition` measuring `value`; registering a
  // known proposition again just sets the new value.
  Status register_sensor(std::string_view proposition, std::string_view value);
  // A new measurement; refused for a proposition with no sensor.
  Status update_sensor(std::string_view proposition, std::string_view value);
  // The proposition is then measured by nothing (never true).
  Status amputate_sensor(std::string_view proposition);

  // --- Goals -------------------------------------------------------------
  // A goal pv registered twice is one goal (the second is accepted, no-op).
  Status register_goal(std::string_view proposition, std::string_view value);
  Status remove_goal(std::string_view proposition, std::string_view value);

  // --- Skills ------------------------------------------------------------
  // Refused: empty or duplicate name, empty proposition or value,
  // max_invocations < 1. Time proportional to the skill's entries.
  Status register_skill(const SkillSpec& spec);
  // Removes the skill, its entries and its follower links (either end) at
  // once, executing or not. Time proportional to the skill's entries and links.
  Status amputate(std::string_view name);
  Status disable(std::string_view name);
  Status enable(std::string_view name);
  // The skill reports it finished: it stops executing and its activation is
  // reset by the Appendix A formula (algorithm.md A, "Completion"). Returns
  // the new activation. Refused for an unknown or non-executing skill.
  Result<double> complete(std::string_view name);

  // x -> y with weight w (w >= 0, finite); declaring it again sets w.
  Status add_follower(std::string_view from, std::string_view to, double weight = 1.0);

  // Per-agent weights (finite, >= 0): multiply every flow the agent sends.
  Status set_sensor_weight(std::string_view proposition, double weight);
  Status set_goal_weight(std::string_view proposition, std::string_view value, double weight);
  Status set_skill_weight(std::string_view name, double weight);

  // --- Parameters ----------------------------------------------------------
  // By name, value as text: gamma phi delta pi theta theta-decay
  // (numbers), semantics (thesis|effects), max-invocations (integer >= 1,
  // default for skills registered later). Setting theta sets both the
  // current threshold and its reset value.
  Status set(std::string_view name, std::string_view value);
  // The names above plus the read-only threshold (current), n, step.
  Result<std::string> get(std::string_view name) const;
  const Params& params() const;
  Status set_params(const Params& p);  // validated as a whole; theta as in set()
  Status set_semantics(Semantics s);

  // --- The step ------------------------------------------------------------
  StepResult step();

  // Up to n threads (1 to 64) share the thesis step of a network of 2,048
  // skills or more while no observer wants flows. The sums then come out in
  // another order: the numbers agree with one thread's to about 1e-15
  // relative. Default 1.
  Status set_threads(unsigned n);
  unsigned threads() const;

  // --- Queries -------------------------------------------------------------
  std::size_t skill_count() const;            // n
  std::uint64_t steps() const;                // the last completed step (0 before the first)
  double threshold() const;                   // current threshold
  std::vector<SkillInfo> skills() const;      // registration order
  std::optional<SkillInfo> skill(std::string_view name) const;
  bool has_skill(std::string_view name) const;
  std::optional<double> activation(std::string_view name) const;
  std::vector<SensorInfo> sensors() const;    // registration order
  std::optional<std::string> sensor_value(std::string_view proposition) const;
  // Distinct values held: those goals and skills name (a sensor's other values are not kept).
  std::size_t value_count() const;
  // Propositions held: those a sensor, goal or skill names now.
  std::size_t proposition_count() const;
  std::vector<GoalInfo> goals() const;        // registration order
  bool goal_achieved(std::string_view proposition, std::string_view value) const;
  bool all_goals_achieved() const;            // true with no goals

  // Link-visits (one spreader, entry-on-a-list pair processed) of the last
  // step and since construction: the unit the benchmark reports.
  std::uint64_t last_step_link_visits() const;
  std::uint64_t total_link_visits() const;

  // Text descriptions for ASNR-show-network / ASNR-show-agent: sensors with
  // their sk_c / sk_a / sk_d lists as the thesis prints them, goals, skills
  // and parameters. describe_agent accepts a skill name, a sensor's
  // proposition or a goal as "proposition value"; error if none matches.
  std::string describe() const;
  // One sensor (or an unmeasured proposition) with its lists; empty if unknown.
  std::string describe_sensor(std::string_view proposition) const;
  Result<std::string> describe_agent(std::string_view name) const;

  // Tells `o` about the network as it is now, as the events that would
  // build it: every parameter, the sensors with their current values, the
  // goals, the skills (disabled ones then disabled), weights other than 1,
  // the follower links. Activations, the threshold and the step are not
  // events; the next step reports them.
  void replay(Observer& o) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace asn::net
