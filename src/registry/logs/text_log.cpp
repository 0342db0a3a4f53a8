// The thesis-style human log. Wording follows the 1991 registry's log in
// Ch. 5 where it printed the line; the other lines follow the same pattern
// (docs/logs.md lists every one).
#include "asn/logs/text_log.hpp"

#include <cstdio>

#include "asn/network/network.hpp"

namespace asn::logs {

using asn::net::FlowKind;

std::string format_f(double v) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%f", v);
  return buf;
}

namespace {
std::string angle(std::string_view s) { return "<" + std::string(s) + ">"; }
}  // namespace

void TextLog::text(const std::string& block) {
  // A block may hold several lines; the sink adds the final newline.
  std::string_view b = block;
  if (!b.empty() && b.back() == '\n') b.remove_suffix(1);
  sink_.line(b);
}

void TextLog::command(std::string_view t) { text("Evaluating command: " + std::string(t)); }
void TextLog::note(std::string_view t) { text(std::string(t)); }

void TextLog::on_step_begin(const asn::net::Network&, std::uint64_t step) {
  text("**** Time Step [" + std::to_string(step) + "]:");
}

void TextLog::on_flow(const asn::net::Network&, const asn::net::Flow& f) {
  std::string amt = format_f(f.amount);
  std::string to = angle(f.to), from = angle(f.from), via = angle(f.via);
  switch (f.kind) {
    case FlowKind::state:
      text("sending [" + amt + "] activation to skill " + to + " from sensor " + from + ".");
      break;
    case FlowKind::goal:
      text("sending [" + amt + "] activation to skill " + to + " from goal " + from + " = " +
           angle(f.value) + ".");
      break;
    case FlowKind::protected_goal:
      text("protected goal " + from + " = " + angle(f.value) + " decreases (inhibits) skill " + to +
           " with " + amt + ".");
      break;
    case FlowKind::backward:
      text("sending [" + amt + "] activation backward to skill " + to + " from skill " + from +
           " for " + via + ".");
      break;
    case FlowKind::forward:
      text("sending [" + amt + "] activation forward to skill " + to + " from skill " + from +
           " for " + via + ".");
      break;
    case FlowKind::follower:
      text("sending [" + amt + "] activation to follower skill " + to + " from skill " + from + ".");
      break;
    case FlowKind::conflicter:
      text("skill " + from + " decreases (inhibits) skill " + to + " with " + amt + " for " + via +
           ".");
      break;
  }
}

void TextLog::on_step_end(const asn::net::Network&, const asn::net::StepReport& r) {
  std::string b = "Skills' activation level before decay:\n";
  for (const auto& l : r.before) b += "skill " + angle(l.name) + " = " + format_f(l.activation) + "\n";
  if (r.decayed) {
    b += "Skills' activation level after decay:\n";
    for (const auto& l : r.after) b += "skill " + angle(l.name) + " = " + format_f(l.activation) + "\n";
  } else {
    b += "Didn't need to decay skills' activation level this time.\n";
  }
  if (!r.selected.empty()) {
    b += "skill " + angle(r.selected) + " has been determined to be active.\n";
    b += "resetting threshold to " + format_f(r.threshold);
  } else {
    b += "lowering threshold to " + format_f(r.threshold);
  }
  text(b);
}

void TextLog::on_register_sensor(const asn::net::Network&, std::string_view p, std::string_view v) {
  text("registered sensor " + angle(p) + " with value " + angle(v) + ".");
}

void TextLog::on_sensor(const asn::net::Network& net, std::string_view p, std::string_view) {
  text("the newly updated sensor looks like this:\n" + net.describe_sensor(p));
}

void TextLog::on_amputate_sensor(const asn::net::Network&, std::string_view p) {
  text("amputated sensor " + angle(p) + " from the skill network.");
}

void TextLog::on_register_goal(const asn::net::Network&, std::string_view p, std::string_view v) {
  text("registered goal " + angle(p) + " = " + angle(v) + ".");
}

void TextLog::on_remove_goal(const asn::net::Network&, std::string_view p, std::string_view v) {
  text("removed goal " + angle(p) + " = " + angle(v) + ".");
}

void TextLog::on_register_skill(const asn::net::Network& net, std::string_view name) {
  auto s = net.skill(name);
  std::string b = "registered skill " + angle(name) + ".";
  const std::pair<const asn::net::PvList*, const char*> lists[] = {
      {&s->condition, "sk_c"}, {&s->add, "sk_a"}, {&s->del, "sk_d"}};
  for (const auto& [l, tag] : lists)
    for (const auto& pv : *l)
      b += "\nadded the skill " + angle(name) + " and the pv " + angle(pv.proposition) + " = " +
           angle(pv.value) + " to sensor " + angle(pv.proposition) + "'s " + tag + " list.";
  text(b);
}

void TextLog::on_completed(const asn::net::Network&, std::string_view name, double, double reset,
                           int, int, int, int) {
  // The thesis printed a full reset as "0.0"; other values get "%f".
  text("just reset skill " + angle(name) + "'s activation level to " +
       (reset == 0.0 ? std::string("0.0") : format_f(reset)));
}

void TextLog::on_disabled(const asn::net::Network&, std::string_view name) {
  text("marked skill " + angle(name) + " as disabled.");
}

void TextLog::on_enabled(const asn::net::Network&, std::string_view name) {
  text("marked skill " + angle(name) + " as enabled.");
}

void TextLog::on_amputated(const asn::net::Network&, std::string_view name) {
  text("amputated skill " + angle(name) + " from the skill network.");
}

void TextLog::on_param(const asn::net::Network&, std::string_view name, std::string_view value) {
  text("set parameter " + std::string(name) + " to " + std::string(value) + ".");
}

void TextLog::on_follower(const asn::net::Network&, std::string_view from, std::string_view to,
                          double w) {
  text("added follower link from skill " + angle(from) + " to skill " + angle(to) +
       " with weight " + asn::net::format_number(w) + ".");
}

void TextLog::on_weight(const asn::net::Network&, std::string_view kind, std::string_view name,
                        double w) {
  text("set the weight of " + std::string(kind) + " " + angle(name) + " to " +
       asn::net::format_number(w) + ".");
}

}  // namespace asn::logs
