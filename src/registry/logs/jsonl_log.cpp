// The JSONL trace: one object per line (docs/logs.md). Each record is built
// in one reused buffer and handed to the sink whole; no temporaries.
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
  append_uint(l, net.steps());
}

void key(std::string& l, const char* k) {
  l += ",\"";
  l += k;
  l += "\":";
}

void field(std::string& l, const char* k, std::string_view s) {
  key(l, k);
  append_json_string(l, s);
}

void number(std::string& l, const char* k, double v) {
  key(l, k);
  append_json_number(l, v);
}

void pv_array(std::string& l, const char* k, const asn::net::PvList& pvs) {
  key(l, k);
  l += '[';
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

// What follows a flow's "to" name, up to its amount, by kind.
std::string_view kind_and_amount(FlowKind k) {
  switch (k) {
    case FlowKind::state: return ",\"kind\":\"state\",\"amount\":";
    case FlowKind::goal: return ",\"kind\":\"goal\",\"amount\":";
    case FlowKind::protected_goal: return ",\"kind\":\"protected-goal\",\"amount\":";
    case FlowKind::backward: return ",\"kind\":\"backward\",\"amount\":";
    case FlowKind::forward: return ",\"kind\":\"forward\",\"amount\":";
    case FlowKind::follower: return ",\"kind\":\"follower\",\"amount\":";
    case FlowKind::conflicter: return ",\"kind\":\"conflicter\",\"amount\":";
  }
  return ",\"kind\":\"?\",\"amount\":";
}

}  // namespace

void JsonlLog::levels(std::span<const asn::net::SkillLevel> ls) {
  line_ += '{';
  for (std::size_t i = 0; i < ls.size(); ++i) {
    if (i) line_ += ',';
    keys_.append(line_, i, ls[i].name);
    append_json_number(line_, ls[i].activation);
    // A large network's record goes out in pieces: the buffer stays small.
    if (line_.size() >= kSpill) {
      sink_.put(line_);
      line_.clear();
    }
  }
  line_ += '}';
}

void JsonlLog::command(const asn::net::Network& net, std::string_view text) {
  open(line_, "command", net);
  field(line_, "command", text);
  finish();
}

void JsonlLog::on_step_begin(const asn::net::Network&, std::uint64_t) {
  flows_.clear();  // its memory was judged at the end of the last step
  flow_count_ = 0;
}

void JsonlLog::on_flow(const asn::net::Network&, const asn::net::Flow& f) {
  if (!opt_.flows) return;
  ++flow_count_;
  if (opt_.flow_limit != 0 && flow_count_ > opt_.flow_limit) {
    // Over the limit: none of this step's flows is listed, only counted.
    if (flow_count_ == opt_.flow_limit + 1) reset_buffer(flows_);
    return;
  }
  std::string& l = flows_;
  l += flow_count_ == 1 ? "{\"from\":" : ",{\"from\":";
  append_json_string(l, f.from);
  l += ",\"to\":";
  append_json_string(l, f.to);
  l += kind_and_amount(f.kind);
  append_json_number(l, f.amount);
  l += ",\"via\":";
  if (f.kind == FlowKind::follower) l += "null";
  else append_json_string(l, f.via);
  if (f.kind == FlowKind::goal || f.kind == FlowKind::protected_goal) {
    l += ",\"value\":";
    append_json_string(l, f.value);
  }
  l += '}';
}

void JsonlLog::on_step_end(const asn::net::Network&, const asn::net::StepReport& r) {
  std::string& l = line_;
  l.clear();
  l += "{\"type\":\"step\",\"step\":";
  append_uint(l, r.step);
  l += ",\"before\":";
  levels(r.before);
  l += ",\"after\":";
  if (r.decayed) levels(r.after);
  else l += "null";
  l += ",\"selected\":";
  if (r.selected.empty()) l += "null";
  else append_json_string(l, r.selected);
  number(l, "threshold", r.threshold);
  if (!opt_.flows) {
    l += "}\n";
    sink_.lines(l);
  } else if (opt_.flow_limit != 0 && r.flows > opt_.flow_limit) {
    // The network's count: over every limit, the flows were counted, not heard.
    l += ",\"flows_omitted\":";
    append_uint(l, r.flows);
    l += ",\"flow_limit\":";
    append_uint(l, opt_.flow_limit);
    l += "}\n";
    sink_.lines(l);
  } else {
    // The flow array was built as the flows came; it is written after the
    // head rather than copied into it.
    l += ",\"flows\":[";
    sink_.put(l);
    sink_.put(flows_);
    sink_.put("]}\n");
    sink_.end();
  }
  reset_buffer(line_);
  reset_buffer(flows_);
  flow_count_ = 0;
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
  // Only a log opened or switched on again meets a skill still executing (Network::replay).
  if (s->executing) {
    key(line_, "executing");
    line_ += "true";
  }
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
  line_ += "}\n";
  sink_.lines(line_);
}

}  // namespace asn::logs
