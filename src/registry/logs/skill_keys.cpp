#include "asn/logs/skill_keys.hpp"

#include "asn/logs/json.hpp"

namespace asn::logs {

void SkillKeys::append(std::string& out, std::size_t i, std::string_view name) {
  std::size_t start = i == 0 || i > end_.size() ? 0 : end_[i - 1];
  if (i < end_.size()) {
    std::string_view key(text_.data() + start, end_[i] - start);
    // A key that needed no escaping is the name in quotes plus a colon.
    if (key.size() == name.size() + 3 && key.substr(1, name.size()) == name) {
      out += key;
      return;
    }
  }
  if (i > end_.size()) {  // not reached in step order: no caching
    append_json_string(out, name);
    out += ':';
    return;
  }
  // A new skill, or the order changed from here: keys from i on are rebuilt.
  text_.resize(start);
  end_.resize(i);
  append_json_string(text_, name);
  text_ += ':';
  end_.push_back(static_cast<std::uint32_t>(text_.size()));
  out.append(text_, start, std::string::npos);
}

}  // namespace asn::logs
