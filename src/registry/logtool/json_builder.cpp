#include "json_builder.hpp"

#include <string>
#include <utility>
#include <vector>

namespace asn::logtool {

namespace {

class Builder final : public nlohmann::json_sax<Json> {
 public:
  Builder(Json& root, bool skip_flows) : root_(root), skip_flows_(skip_flows) {}
  std::string error;

  bool null() override { return put(Json(nullptr)); }
  bool boolean(bool v) override { return put(Json(v)); }
  bool number_integer(number_integer_t v) override { return put(Json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return put(Json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return put(Json(v)); }
  bool string(string_t& v) override { return put(Json(std::move(v))); }
  bool binary(binary_t& v) override { return put(Json::binary(std::move(v))); }

  bool start_object(std::size_t) override { return open(Json::object()); }
  bool start_array(std::size_t) override { return open(Json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& k) override {
    if (skipping_ == 0 && skip_flows_ && open_.size() == 1 && k == "flows") skip_next_ = true;
    key_ = std::move(k);
    return true;
  }

  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    error = e.what();
    return false;
  }

 private:
  // Where the next value goes: the root, the end of the open array, or
  // the open object under the last key.
  Json* put(Json v) {
    if (skip_next_ || skipping_ > 0) {
      skip_next_ = false;
      return &skipped_;
    }
    if (open_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Json& top = *open_.back();
    if (top.is_array()) {
      auto& a = top.get_ref<Json::array_t&>();
      a.push_back(std::move(v));
      return &a.back();
    }
    auto& members = static_cast<Json::object_t::Container&>(top.get_ref<Json::object_t&>());
    members.emplace_back(std::move(key_), std::move(v));
    return &members.back().second;
  }

  // Containers stay where put() left them: a parent grows only after its
  // open child is closed.
  bool open(Json v) {
    // Printing, comparing and freeing a value recurse once per level: a line of a
    // million '[' (a corrupt or hostile file) would overflow the stack.
    if (open_.size() + skipping_ >= kMaxJsonDepth) {
      error = "arrays and objects nested more than " + std::to_string(kMaxJsonDepth) +
              " deep: no registry writes such a record";
      return false;
    }
    if (skip_next_ || skipping_ > 0) {
      skip_next_ = false;
      ++skipping_;
      return true;
    }
    open_.push_back(put(std::move(v)));
    return true;
  }

  bool close() {
    if (skipping_ > 0)
      --skipping_;
    else
      open_.pop_back();
    return true;
  }

  Json& root_;
  bool skip_flows_;
  std::vector<Json*> open_;
  std::string key_;
  bool skip_next_ = false;  // the value under the last key is dropped
  unsigned skipping_ = 0;   // depth inside a dropped container
  Json skipped_;
};

}  // namespace

bool build_json(const std::string& line, bool skip_flows, Json& out, std::string& error) {
  out = Json();
  Builder b(out, skip_flows);
  if (Json::sax_parse(line, &b)) return true;
  error = b.error;
  return false;
}

}  // namespace asn::logtool
