// The seven flow kinds as the trace names them, in the order a step
// computes them, with the headings asn-log prints for them.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "asn/network/observer.hpp"
#include "run_reader.hpp"

namespace asn::logtool {

inline constexpr std::array<asn::net::FlowKind, 7> kFlowKinds = {
    asn::net::FlowKind::state,    asn::net::FlowKind::goal,     asn::net::FlowKind::protected_goal,
    asn::net::FlowKind::backward, asn::net::FlowKind::forward,  asn::net::FlowKind::follower,
    asn::net::FlowKind::conflicter};

// "protected-goal" -> FlowKind::protected_goal (names from asn::net::to_string).
std::optional<asn::net::FlowKind> parse_kind(std::string_view name);

// "protected goals", "conflicters", ...
std::string_view heading(asn::net::FlowKind k);

// Whether the target loses the amount (protected goals, conflicters).
bool takes_away(asn::net::FlowKind k);

// A network Flow viewing the strings of `r` (valid while `r` lives).
asn::net::Flow to_flow(const FlowRecord& r, asn::net::FlowKind kind);

}  // namespace asn::logtool
