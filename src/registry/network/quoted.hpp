// A name or value in double quotes, for error messages.
#pragma once

#include <string>
#include <string_view>

namespace asn::net {

inline std::string quoted(std::string_view s) { return "\"" + std::string(s) + "\""; }

}  // namespace asn::net
