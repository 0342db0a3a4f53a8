// The `"name":` keys of a step record's activation objects, escaped once and
// reused step after step: the skills come in registration order, which
// changes only when one registers or is amputated. Each key is checked
// against the name it is used for, so a writer attached late, or one that
// missed an event, still writes the right names (it re-escapes from the
// first skill that differs).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace asn::logs {

class SkillKeys {
 public:
  // Appends `"name":` for the i-th skill of the step, named `name`.
  void append(std::string& out, std::size_t i, std::string_view name);

 private:
  std::string text_;               // every key, one after another
  std::vector<std::uint32_t> end_; // where key i ends in text_
};

}  // namespace asn::logs
