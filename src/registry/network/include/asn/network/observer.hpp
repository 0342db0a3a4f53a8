// What a step and the events between steps report to whoever listens (the
// log writers). A network with no observer attached does no reporting work.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace asn::net {

class Network;

// The seven kinds of activation transfer of one step.
enum class FlowKind {
  state,      // sensor -> skill (a true condition)
  goal,       // goal -> skill that achieves it
  protected_goal,  // achieved goal -> skill that would undo it (negative)
  backward,   // non-executable skill -> a skill that makes its condition true
  forward,    // executable skill -> a skill whose condition it makes true
  follower,   // executing skill -> its declared follower
  conflicter, // skill with a true condition -> skill that would undo it (negative)
};

std::string_view to_string(FlowKind k);

// One transfer. `amount` is what the target gains (positive) or loses
// (protected_goal and conflicter report the amount taken, as a positive
// number, after the min(..., a(t-1)) clamp). Views are valid only during
// the callback.
struct Flow {
  FlowKind kind;
  std::string_view from;   // skill name, or the sensor's / goal's proposition
  std::string_view to;     // the receiving skill
  double amount;
  std::string_view via;    // the proposition the flow went through (empty for follower)
  std::string_view value;  // state: value measured; goal kinds: the goal's value;
                           // skill links: the value of the spreader's entry
};

// A skill's activation at one point of the step.
struct SkillLevel {
  std::string_view name;
  double activation;
};

// The end of one step. Skills are in registration order.
struct StepReport {
  std::uint64_t step;                  // number of this step (from 1)
  std::span<const SkillLevel> before;  // after all flows, before decay
  std::span<const SkillLevel> after;   // after decay; empty when !decayed
  bool decayed;
  std::string_view selected;           // empty when nothing was selected
  double threshold;                    // after this step's update
  bool threshold_reset;                // true: reset (selection); false: lowered
  // How many flows the step had, whether or not they were reported through
  // on_flow (none are when every observer's flow_limit() is below this);
  // 0 when no observer wants flows.
  std::uint64_t flows = 0;
};

// Override what you need; every callback defaults to nothing. `net` is the
// network in its state right after the event (queries are allowed; changing
// it from a callback is not).
class Observer {
 public:
  virtual ~Observer() = default;

  // The step.
  virtual void on_step_begin(const Network& /*net*/, std::uint64_t /*step*/) {}
  virtual void on_flow(const Network& /*net*/, const Flow& /*flow*/) {}
  // Whether on_flow is wanted. When no observer wants flows, the step
  // computes them in bulk (the fast way) and reports only its begin and end.
  virtual bool wants_flows() const { return true; }
  // The most flows of one step this observer lists; 0: every flow. When a
  // step has more flows than every observer that wants them lists, the
  // step counts them without reporting any (StepReport::flows).
  virtual std::uint64_t flow_limit() const { return 0; }
  virtual void on_step_end(const Network& /*net*/, const StepReport& /*report*/) {}

  // Events between steps.
  virtual void on_register_sensor(const Network& /*net*/, std::string_view /*proposition*/,
                                  std::string_view /*value*/) {}
  virtual void on_sensor(const Network& /*net*/, std::string_view /*proposition*/,
                         std::string_view /*value*/) {}
  virtual void on_amputate_sensor(const Network& /*net*/, std::string_view /*proposition*/) {}
  virtual void on_register_goal(const Network& /*net*/, std::string_view /*proposition*/,
                                std::string_view /*value*/) {}
  virtual void on_remove_goal(const Network& /*net*/, std::string_view /*proposition*/,
                              std::string_view /*value*/) {}
  // The skill is registered; Network::skill(name) describes it.
  virtual void on_register_skill(const Network& /*net*/, std::string_view /*name*/) {}
  // A completion: the activation went from `before` to `reset`; `cur`, `max`,
  // `true_count` and `made` are the terms of the reset formula.
  virtual void on_completed(const Network& /*net*/, std::string_view /*name*/, double /*before*/,
                            double /*reset*/, int /*cur*/, int /*max*/, int /*true_count*/,
                            int /*made*/) {}
  virtual void on_disabled(const Network& /*net*/, std::string_view /*name*/) {}
  virtual void on_enabled(const Network& /*net*/, std::string_view /*name*/) {}
  // Called after the skill left the network (it is no longer queryable).
  virtual void on_amputated(const Network& /*net*/, std::string_view /*name*/) {}
  // A parameter took a new value (`value` as get() prints it).
  virtual void on_param(const Network& /*net*/, std::string_view /*name*/,
                        std::string_view /*value*/) {}
  virtual void on_follower(const Network& /*net*/, std::string_view /*from*/,
                           std::string_view /*to*/, double /*weight*/) {}
  // kind is "sensor", "goal" or "skill"; for a goal, name is "proposition value".
  virtual void on_weight(const Network& /*net*/, std::string_view /*kind*/,
                         std::string_view /*name*/, double /*weight*/) {}
};

}  // namespace asn::net
