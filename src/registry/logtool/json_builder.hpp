// One JSONL line into a Json value, built from the parser's events.
// ordered_json's own parser looks for an earlier copy of every key it adds,
// so an object of n keys costs n^2: a step record of a 20,000-skill network
// took about half a second. This builder appends each key in the order written and
// keeps a key written twice twice (the registry writes each once;
// parse_step refuses a skill listed twice). With skip_flows, the record's
// top-level "flows" is dropped unbuilt.
#pragma once

#include <cstddef>
#include <string>

#include "run_reader.hpp"

namespace asn::logtool {

// A registry's records nest three deep (a register record's condition list
// of pairs); a line nested deeper than this is refused unbuilt.
inline constexpr std::size_t kMaxJsonDepth = 64;

// False on malformed JSON, with nlohmann's message in `error`, or on a line
// nested deeper than kMaxJsonDepth, with a sentence of its own.
bool build_json(const std::string& line, bool skip_flows, Json& out, std::string& error);

}  // namespace asn::logtool
