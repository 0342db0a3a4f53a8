// Names of the flow kinds, as the JSONL trace writes them.
#include "asn/network/observer.hpp"

namespace asn::net {

std::string_view to_string(FlowKind k) {
  switch (k) {
    case FlowKind::state: return "state";
    case FlowKind::goal: return "goal";
    case FlowKind::protected_goal: return "protected-goal";
    case FlowKind::backward: return "backward";
    case FlowKind::forward: return "forward";
    case FlowKind::follower: return "follower";
    case FlowKind::conflicter: return "conflicter";
  }
  return "unknown";
}

}  // namespace asn::net
