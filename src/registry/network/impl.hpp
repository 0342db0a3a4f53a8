// The network's private layout, chosen for the step's inner loops:
// interned proposition / value / pv ids; per list kind, every proposition's
// list of skill references packed into one store and every skill's entries
// packed into another (segments.hpp), so the step walks memory in order; and
// the hot per-skill numbers in contiguous arrays indexed by a dense slot.
// Amputation swap-removes (the last skill moves into the hole); the
// registration order survives as each skill's `order` key, used for
// tie-breaks and for printing.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "asn/network/network.hpp"
#include "crew.hpp"
#include "debts.hpp"
#include "segments.hpp"

namespace asn::net {

using Id = std::uint32_t;
inline constexpr Id kNone = std::numeric_limits<Id>::max();
// A sensor's value that no goal or skill names: not interned (a sensor reporting a number keeps
// no table of every number it reported), and never equal to an entry's or a goal's value.
inline constexpr Id kUnnamed = kNone - 1;

// Heterogeneous lookup, so a string_view finds a std::string key unallocated.
struct SvHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};
struct SvEq {
  using is_transparent = void;
  bool operator()(std::string_view a, std::string_view b) const { return a == b; }
};
template <class V>
using NameMap = std::unordered_map<std::string, V, SvHash, SvEq>;

// One entry of a proposition's list: which skill, that entry's value, and
// the length of the skill's list it belongs to (#c_x, #a_x, #d_x or #e_x),
// both copied here so the inner loop reads nothing else about the skill.
struct Ref {
  Id slot;
  Id value;
  std::uint32_t n;
};

// One pv entry of a skill's condition / add / delete / effect list (its
// value is pvs[pv].value); `truth` is whether the sensor measures it now,
// kept up to date by the sensor events so the step tests it without a
// lookup. Eight bytes: the step streams every skill's entries. Where the
// entry sits in its proposition's list (for O(1) removal) is kept beside
// it, in Impl::places, which the step never reads.
struct Entry {
  Id prop;
  std::uint32_t pv : 31;
  std::uint32_t truth : 1;
};

enum ListKind { kCond = 0, kAdd = 1, kDel = 2, kEff = 3 };

// How a thesis step treats its flows: not at all, counted only (the
// numbers of a silent step, and how many flows a reporting step would
// report), or each reported to the observers.
enum class Pass { silent, count, report };

// One thread's part of the thesis step (spread_thesis.cpp): its skills,
// and what they send, summed where no other thread writes; the lanes are
// added up at the end of the step. The effects step, on one thread, uses
// lane 0's scratch.
struct alignas(64) Lane {  // a cache line of its own: two lanes never share one
  Id lo = 0, hi = 0;               // its skills: slots [lo, hi)
  Id plo = 0, phi = 0;             // its propositions, for adding up the shares
  std::vector<double> in;          // flows to each skill from this lane's skills
  std::vector<double> back;        // backward shares sent through each proposition
  Debts debts;                     // what the skill being walked is owed
  std::vector<std::uint32_t> prop_stamp;
  std::vector<std::uint32_t> slot_stamp;  // effects: each skill once per condition
  std::uint32_t stamp_no = 0;
  std::uint64_t visits = 0;
  std::uint64_t flows = 0;  // counted by Pass::count
  double settled = 0.0;     // its skills' new activations, summed (settle)
  std::uint32_t next_stamp() { return ++stamp_no; }
};

struct Prop {
  std::string name;
  bool has_sensor = false;
  Id sensor_value = kNone;  // kNone when no sensor, kUnnamed when no entry names it
  std::string sensor_text;  // the sensor's value as reported
  Id sensor_pv = kNone;     // pv id of (this, sensor_value), kNone when unknown
  double sensor_weight = 1.0;
  std::uint32_t effect_skills = 0;  // skills with at least one effect on p
};

// Counts by exact pv, kept up to date by registration and amputation.
struct PvCounts {
  Id prop;
  Id value;
  std::uint32_t cond = 0;    // skills with this condition
  std::uint32_t add = 0;     // skills with it on the add list
  std::uint32_t del = 0;     // skills with it on the delete list
  std::uint32_t effect = 0;  // skills with it as an effect
  std::uint32_t single = 0;  // skills whose only effect on prop is this one
};

struct Goal {
  Id prop;
  Id value;
  Id pv;
  double weight = 1.0;
};

// The cold part of a skill; its entries and hot numbers live in Impl's arrays.
struct Skill {
  std::string name;
  std::uint64_t id = 0;  // stable, increasing: the registration order
  int max_invocations = 3;
  int cur = 0;                // fixed when selected (completion formula)
  std::vector<std::pair<std::uint64_t, double>> followers;  // to (id), weight
  std::vector<std::uint64_t> leaders;                       // ids with a link to this one
};

struct Network::Impl {
  Params params;
  double threshold = 45.0;
  std::uint64_t step_no = 0;
  std::uint64_t next_id = 1;
  std::uint64_t last_visits = 0;
  std::uint64_t total_visits = 0;
  std::uint64_t flows = 0;  // this step's flows, reported (emit) or counted
  // The registry's sequence of selections, as needed for `cur`.
  std::uint64_t last_selected = 0;
  int run_length = 0;

  std::vector<Observer*> observers;

  // Interning.
  NameMap<Id> prop_ids;
  std::vector<Id> free_props;  // slots of propositions nothing names, for new names
  NameMap<Id> value_ids;
  std::vector<Prop> props;
  // C(p), A(p), D(p), E(p) (effects: distinct per skill), by proposition.
  Segments<Ref> lists[4] = {Segments<Ref>(true), Segments<Ref>(true), Segments<Ref>(true),
                            Segments<Ref>(true)};
  // Per sensed proposition: what the state gives each true condition on it
  // before the division by the skill's #c (phi / #C(p), weighted). Worked
  // out again (weigh_state) only when phi or state_version has moved:
  // state_version is bumped by every change to the sensors, their weights
  // or the condition lists; a sensor's new value changes none of it.
  std::vector<double> state_in;
  std::uint64_t state_version = 1, state_weighed = 0;
  double state_phi = 0.0;
  std::uint64_t state_visits = 0;  // the state's link-visits per step
  // Per slot: what the state gives the skill (its true conditions' shares,
  // summed, over #c_x), worked out again for every skill when the shares
  // are, and otherwise only for the skills whose condition a sensor event
  // made true or false (listed in stale_slots, flagged in stale).
  std::vector<double> state_of;
  std::vector<std::uint8_t> stale;
  std::vector<Id> stale_slots;
  std::vector<std::string> values;
  std::unordered_map<std::uint64_t, Id> pv_ids;
  std::vector<PvCounts> pvs;

  std::vector<Id> sensors;  // props with a sensor, registration order
  std::vector<Goal> goals;  // registration order

  // Skills by slot.
  NameMap<std::uint64_t> skill_ids;
  std::unordered_map<std::uint64_t, Id> slot_of;
  std::vector<Skill> skills;
  // Each skill's condition / add / delete / effect entries, by slot.
  Segments<Entry> entries[4] = {Segments<Entry>(false), Segments<Entry>(false),
                                Segments<Entry>(false), Segments<Entry>(false)};
  // Where each of those entries sits in its proposition's list: the same
  // segments, entry for entry (both are only ever added and removed together).
  Segments<Id> places[4] = {Segments<Id>(false), Segments<Id>(false), Segments<Id>(false),
                            Segments<Id>(false)};
  std::vector<double> act;       // a(t)
  std::vector<double> inc;       // this step's sum of flows
  std::vector<double> weight;
  std::vector<std::uint8_t> executable, executing, disabled;
  // Per slot: conditions not true now, and effects (add or delete entries)
  // not true now; executable is computed from them at each step.
  std::vector<std::uint32_t> false_conds, open_effects;
  // Per slot: one bit per true condition's proposition (prop_bit), so the
  // thesis step can rule out Maes' exception without reading the skill's list.
  std::vector<std::uint64_t> true_bits;

  // The thesis step's lanes: one, or kLanes for a network of
  // kParallelFrom skills or more, run by up to `threads` threads.
  static constexpr std::size_t kParallelFrom = 2048;
  static constexpr unsigned kLanes = 2;
  unsigned threads = 1;
  std::vector<Lane> lanes;
  std::unique_ptr<Crew> crew;

  // Slots in registration order, rebuilt lazily after an amputation.
  mutable std::vector<Id> order;
  mutable bool order_dirty = false;

  // --- helpers (network.cpp) ---
  Id intern_prop(std::string_view name);
  // Gives p's slot back for a new name once no sensor, goal or skill names it any more.
  void release_prop(Id p);
  Id intern_value(std::string_view v);
  Id intern_pv(Id prop, Id value);
  Id find_prop(std::string_view name) const;
  // The id of a value a sensor reports: its interned id, or kUnnamed if nothing names it.
  Id sensed(std::string_view v) const;
  Id find_value(std::string_view v) const;
  Id find_pv(Id prop, Id value) const;
  Id find_slot(std::string_view name) const;
  bool is_true(const Entry& e) const { return e.truth; }
  Id value_of(const Entry& e) const { return pvs[e.pv].value; }
  static std::uint64_t prop_bit(Id prop) { return std::uint64_t{1} << (prop * 0x9E3779B1u >> 26); }
  std::uint64_t bits_of_true(std::span<const Entry> conds) const {
    std::uint64_t b = 0;
    for (const Entry& e : conds) b |= e.truth ? prop_bit(e.prop) : 0;
    return b;
  }
  void sense(Id prop, Id value);  // a sensor's new value (kNone: none), entries updated
  std::span<Entry> list(Id slot, int k) { return entries[k].at(slot); }
  std::span<const Entry> list(Id slot, int k) const { return entries[k].at(slot); }
  std::span<Id> places_of(Id slot, int k) { return places[k].at(slot); }
  std::span<const Id> places_of(Id slot, int k) const { return places[k].at(slot); }
  const std::vector<Id>& slots_in_order() const;
  void reset_stamps_if_needed();

  // --- the step (step.cpp, spread_thesis.cpp, spread_effects.cpp) ---
  void mark_executable();
  void clear_flows();  // this step's sums, visits and flow count to zero
  // a(t) from a(t-1) and this step's sums, for skills [lo, hi); their total.
  double settle(Id lo, Id hi);
  void settle_lane(unsigned t);  // lane t's skills, their total kept in the lane
  double settled() const;        // the lanes' totals, added in lane order
  void lay_lanes(unsigned count);  // `count` lanes, sized for the network
  // The thesis flows into this step's sums; with `settles`, each lane then
  // also settles its skills (on its own thread).
  void spread_thesis(Pass pass, bool settles);
  double state_part(Id prop) const;
  void weigh_state();
  void weigh_skill_state(Id slot);
  template <Pass P>
  void send_thesis(Lane& lane);
  void send_thesis(Lane& lane, Pass pass);  // the instance for `pass`
  void add_up_shares(unsigned lane);
  void gather_thesis(unsigned lane);
  void spread_effects(bool report);
  // A reported step's flows are held while it spreads, then handed on in
  // the log's order (hand_on_flows): by kind as Appendix A runs them, then
  // by sender (a sensor's or goal's place, a skill's registration), by the
  // sender's entry or follower link, and by the receiver's registration.
  // The spreading meets them skill by skill, in slot order, which an
  // amputation changes.
  struct HeldFlow {
    FlowKind kind;
    std::uint64_t from;   // the sender's rank
    std::uint32_t group;  // its entry (or follower link) the flow went through
    std::uint64_t to;     // the receiver's id
    Flow flow;
  };
  std::vector<HeldFlow> held;
  void emit(FlowKind kind, std::uint64_t from_rank, std::size_t group, std::string_view from,
            Id to_slot, double amount, std::string_view via_name, std::string_view value);
  void hand_on_flows();

  // Back-reference from a Network to hand observers.
  const Network* self = nullptr;
};

}  // namespace asn::net
