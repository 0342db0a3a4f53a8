// The JSONL trace: one object per line, flushed per line (docs/logs.md).
#include "asn/logs/jsonl_log.hpp"

#include "asn/logs/json.hpp"
#include "asn/network/network.hpp"

namespace asn::logs {

using asn::net::FlowKind;

namespace {

// Starts a record: {"type":T,"step":N
void open(std::string& l, const char* type, const asn::net::Network& net) {
  l.clear();
  l += "{\"type\":\"";
  l += type;
  l += "\",\"step\":";
  l += std::to_string(net.steps());
}

void field(std::string& l, const char* key, std::string_view s) {
  l += ",\"";
  l += key;
  l += "\":";
  append_json_string(l, s);
}

void number(std::string& l, const char* key, double v) {
  l += ",\"";
  l += key;
  l += "\":";
  append_json_number(l, v);
}

void levels(std::string& l, std::span<const asn::net::SkillLevel> ls) {
  l += '{';
  bool first = true;
  for (const auto& s : ls) {
    if (!first) l += ',';
    first = false;
    append_json_string(l, s.name);
    l += ':';
    append_json_number(l, s.activation);
  }
  l += '}';
}

void pv_array(std::string& l, const char* key, const asn::net::PvList& pvs) {
  l += ",\"";
  l += key;
  l += "\":[";
  for (std::size_t i = 0; i < pvs.size(); ++i) {
    if (i) l += ',';
    l += '[';
    append_json_string(l, pvs[i].proposition);
    l += ',';
    append_json_string(l, pvs[i].value);
    l += ']';
  }
  l += ']';
}

}  // namespace

void JsonlLog::command(const asn::net::Network& net, std::string_view text) {
  open(line_, "command", net);
  field(line_, "command", text);
  finish();
}

void JsonlLog::on_step_begin(const asn::net::Network&, std::uint64_t) { flows_.clear(); }

void JsonlLog::on_flow(const asn::net::Network&, const asn::net::Flow& f) {
  if (!opt_.flows) return;
  if (!flows_.empty()) flows_ += ',';
  flows_ += "{\"from\":";
  append_json_string(flows_, f.from);
  flows_ += ",\"to\":";
  append_json_string(flows_, f.to);
  flows_ += ",\"kind\":\"";
  flows_ += asn::net::to_string(f.kind);
  flows_ += "\",\"amount\":";
  append_json_number(flows_, f.amount);
  flows_ += ",\"via\":";
  if (f.kind == FlowKind::follower) flows_ += "null";
  else append_json_string(flows_, f.via);
  if (f.kind == FlowKind::goal || f.kind == FlowKind::protected_goal) {
    flows_ += ",\"value\":";
    append_json_string(flows_, f.value);
  }
  flows_ += '}';
}

void JsonlLog::on_step_end(const asn::net::Network&, const asn::net::StepReport& r) {
  std::string& l = line_;
  l.clear();
  l += "{\"type\":\"step\",\"step\":";
  l += std::to_string(r.step);
  l += ",\"before\":";
  levels(l, r.before);
  l += ",\"after\":";
  if (r.decayed) levels(l, r.after);
  else l += "null";
  l += ",\"selected\":";
  if (r.selected.empty()) l += "null";
  else append_json_string(l, r.selected);
  number(l, "threshold", r.threshold);
  if (opt_.flows) {
    l += ",\"flows\":[";
    l += flows_;
    l += ']';
  }
  l += '}';
  sink_.line(l);
  flows_.clear();
}

void JsonlLog::on_register_sensor(const asn::net::Network& net, std::string_view p,
                                  std::string_view v) {
  open(line_, "register", net);
  field(line_, "agent", "sensor");
  field(line_, "proposition", p);
  field(line_, "value", v);
  finish();
}

void JsonlLog::on_sensor(const asn::net::Network& net, std::string_view p, std::string_view v) {
  open(line_, "sensor", net);
  field(line_, "proposition", p);
  field(line_, "value", v);
  finish();
}

void JsonlLog::on_amputate_sensor(const asn::net::Network& net, std::string_view p) {
  open(line_, "amputated", net);
  field(line_, "agent", "sensor");
  field(line_, "name", p);
  finish();
}

void JsonlLog::on_register_goal(const asn::net::Network& net, std::string_view p,
                                std::string_view v) {
  open(line_, "register", net);
  field(line_, "agent", "goal");
  field(line_, "proposition", p);
  field(line_, "value", v);
  finish();
}

void JsonlLog::on_remove_goal(const asn::net::Network& net, std::string_view p,
                              std::string_view v) {
  open(line_, "goal", net);
  field(line_, "change", "removed");
  field(line_, "proposition", p);
  field(line_, "value", v);
  finish();
}

void JsonlLog::on_register_skill(const asn::net::Network& net, std::string_view name) {
  auto s = net.skill(name);
  open(line_, "register", net);
  field(line_, "agent", "skill");
  field(line_, "name", name);
  pv_array(line_, "condition", s->condition);
  pv_array(line_, "add", s->add);
  pv_array(line_, "delete", s->del);
  number(line_, "max_invocations", s->max_invocations);
  finish();
}

void JsonlLog::on_completed(const asn::net::Network& net, std::string_view name, double before,
                            double reset, int cur, int max, int true_count, int made) {
  open(line_, "completed", net);
  field(line_, "skill", name);
  number(line_, "before", before);
  number(line_, "activation", reset);
  number(line_, "cur", cur);
  number(line_, "max", max);
  number(line_, "true", true_count);
  number(line_, "made", made);
  finish();
}

void JsonlLog::on_disabled(const asn::net::Network& net, std::string_view name) {
  open(line_, "disabled", net);
  field(line_, "skill", name);
  finish();
}

void JsonlLog::on_enabled(const asn::net::Network& net, std::string_view name) {
  open(line_, "enabled", net);
  field(line_, "skill", name);
  finish();
}

void JsonlLog::on_amputated(const asn::net::Network& net, std::string_view name) {
  open(line_, "amputated", net);
  field(line_, "agent", "skill");
  field(line_, "name", name);
  finish();
}

void JsonlLog::on_param(const asn::net::Network& net, std::string_view name,
                        std::string_view value) {
  open(line_, "param", net);
  field(line_, "name", name);
  auto num = asn::net::parse_number(value);
  if (num.ok()) number(line_, "value", *num.value);
  else field(line_, "value", value);
  finish();
}

void JsonlLog::on_follower(const asn::net::Network& net, std::string_view from,
                           std::string_view to, double w) {
  open(line_, "follower", net);
  field(line_, "from", from);
  field(line_, "to", to);
  number(line_, "weight", w);
  finish();
}

void JsonlLog::on_weight(const asn::net::Network& net, std::string_view kind,
                         std::string_view name, double w) {
  open(line_, "weight", net);
  field(line_, "kind", kind);
  field(line_, "name", name);
  number(line_, "weight", w);
  finish();
}

// Closes the record being built in line_ and writes it as one line.
void JsonlLog::finish() {
  line_ += '}';
  sink_.line(line_);
}

}  // namespace asn::logs
