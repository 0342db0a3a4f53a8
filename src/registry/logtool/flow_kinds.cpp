// Flow kind names and headings.
#include "flow_kinds.hpp"

namespace asn::logtool {

using asn::net::FlowKind;

std::optional<FlowKind> parse_kind(std::string_view name) {
  for (FlowKind k : kFlowKinds)
    if (asn::net::to_string(k) == name) return k;
  return std::nullopt;
}

std::string_view heading(FlowKind k) {
  switch (k) {
    case FlowKind::state: return "state (sensors)";
    case FlowKind::goal: return "goals";
    case FlowKind::protected_goal: return "protected goals";
    case FlowKind::backward: return "backward (to predecessors)";
    case FlowKind::forward: return "forward (to successors)";
    case FlowKind::follower: return "followers";
    case FlowKind::conflicter: return "conflicters (inhibition)";
  }
  return "?";
}

bool takes_away(FlowKind k) { return k == FlowKind::protected_goal || k == FlowKind::conflicter; }

asn::net::Flow to_flow(const FlowRecord& r, FlowKind kind) {
  return asn::net::Flow{kind, r.from, r.to, r.amount, r.via, r.value};
}

}  // namespace asn::logtool
