#include "appcom/registry_name.hpp"

namespace appcom {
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
  if (name.size() > kMaxRegistryNameLength) {
    why = "a registry name has at most " + std::to_string(kMaxRegistryNameLength) + " characters, this one " +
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

}  // namespace appcom
