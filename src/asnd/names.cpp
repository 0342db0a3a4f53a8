// Names arrive from the network and end up in argument vectors and file
// names, so the rule is strict and checked before anything else happens.
#include "asnd/names.hpp"

#include <cstdio>

namespace asnd {
namespace {

bool name_char(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
         c == '_' || c == '.';
}

}  // namespace

bool valid_registry_name(const std::string& name, std::string& why) {
  if (name.empty()) {
    why = "a registry name cannot be empty";
    return false;
  }
  if (name.size() > kMaxNameLength) {
    why = "a registry name has at most " + std::to_string(kMaxNameLength) + " characters, this one " +
          std::to_string(name.size());
    return false;
  }
  if (name[0] == '-' || name[0] == '.') {
    why = "a registry name cannot start with '" + name.substr(0, 1) + "'";
    return false;
  }
  for (unsigned char c : name) {
    if (!name_char(c)) {
      why = "a registry name holds only letters, digits, '-', '_' and '.'";
      return false;
    }
  }
  return true;
}

std::string printable(const std::string& text, std::size_t max) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= max) {
      out += "...";
      break;
    }
    unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  return out;
}

}  // namespace asnd
