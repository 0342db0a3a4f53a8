// The JSON primitives the trace needs, exposed so tools and tests can
// produce exactly the same text.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace asn::logs {

// Appends `s` as a JSON string (quotes included): ", \ and control
// characters escaped (\n \t ... or \u00XX); other bytes, UTF-8 included,
// copied unchanged.
void append_json_string(std::string& out, std::string_view s);

// Appends a finite double in shortest round-trip form (std::to_chars);
// a non-finite value, which the network never produces, becomes null.
void append_json_number(std::string& out, double v);

// Appends a whole number in decimal.
void append_uint(std::string& out, std::uint64_t v);

}  // namespace asn::logs
