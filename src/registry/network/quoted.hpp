// A name or value in double quotes, for error messages.
#pragma once

#include <string>
#include <string_view>

namespace asn::net {

// A word longer than any name (256 bytes) names nothing: it is shown by its
// first 40 bytes and its size, so a 1 MB word does not make a 1 MB message.
inline std::string quoted(std::string_view s) {
  if (s.size() <= 256) return "\"" + std::string(s) + "\"";
  std::size_t cut = 40;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xc0) == 0x80) --cut;
  return "\"" + std::string(s.substr(0, cut)) + "... (" + std::to_string(s.size()) + " bytes)\"";
}

}  // namespace asn::net
