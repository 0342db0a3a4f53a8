// The thesis-style human log. Wording follows the 1991 registry's log in
// Ch. 5 where it printed the line; the other lines follow the same pattern
// (docs/logs.md lists every one). Lines are appended into reused buffers;
// a step's lines are written together at its end.
#include "asn/logs/text_log.hpp"

#include <charconv>

#include "asn/logs/json.hpp"
#include "asn/network/network.hpp"

namespace asn::logs {

using asn::net::FlowKind;

void append_f(std::string& out, double v) {
  char buf[400];  // %f of the largest double: 309 digits and six decimals
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 6);
  out.append(buf, r.ptr);
}

std::string format_f(double v) {
  std::string s;
  append_f(s, v);
  return s;
}

std::string flows_omitted_line(std::uint64_t count, std::uint64_t limit) {
  std::string s;
  append_uint(s, count);
  s += " flows in this step, more than log-flow-limit ";
  append_uint(s, limit);
  s += ": not listed (ASNR-set log-flow-limit 0 lists them all).";
  return s;
}

namespace {

// <s>
std::string& angle(std::string& out, std::string_view s) {
  out += '<';
  out += s;
  out += '>';
  return out;
}

void flow_line(std::string& b, const asn::net::Flow& f) {
  switch (f.kind) {
    case FlowKind::state:
    case FlowKind::goal:
    case FlowKind::backward:
    case FlowKind::forward:
    case FlowKind::follower:
      b += "sending [";
      append_f(b, f.amount);
      b += f.kind == FlowKind::backward   ? "] activation backward to skill "
           : f.kind == FlowKind::forward  ? "] activation forward to skill "
           : f.kind == FlowKind::follower ? "] activation to follower skill "
                                          : "] activation to skill ";
      angle(b, f.to);
      b += f.kind == FlowKind::state  ? " from sensor "
           : f.kind == FlowKind::goal ? " from goal "
                                      : " from skill ";
      angle(b, f.from);
      if (f.kind == FlowKind::goal) angle(b += " = ", f.value);
      if (f.kind == FlowKind::backward || f.kind == FlowKind::forward) angle(b += " for ", f.via);
      break;
    case FlowKind::protected_goal:
      angle(b += "protected goal ", f.from);
      angle(b += " = ", f.value);
      angle(b += " decreases (inhibits) skill ", f.to) += " with ";
      append_f(b, f.amount);
      break;
    case FlowKind::conflicter:
      angle(b += "skill ", f.from);
      angle(b += " decreases (inhibits) skill ", f.to) += " with ";
      append_f(b, f.amount);
      angle(b += " for ", f.via);
      break;
  }
  b += ".\n";
}

}  // namespace

void TextLog::levels(std::span<const asn::net::SkillLevel> ls) {
  std::string& b = buf_;
  for (const auto& l : ls) {
    b += "skill ";
    angle(b, l.name) += " = ";
    append_f(b, l.activation);
    b += '\n';
    // A large network's step goes out in pieces: the buffer stays small.
    if (b.size() >= kSpill) {
      sink_.put(b);
      b.clear();
    }
  }
}

void TextLog::text(std::string_view block) {
  // A block may hold several lines; one newline ends it.
  std::string& b = start();
  b += block;
  if (!b.empty() && b.back() == '\n') b.pop_back();
  write();
}

std::string& TextLog::start() {
  buf_.clear();
  return buf_;
}

void TextLog::write() {
  buf_ += '\n';
  sink_.lines(buf_);
  reset_buffer(buf_);
}

void TextLog::command(std::string_view t) {
  std::string& b = start();
  b += "Evaluating command: ";
  b += t;
  if (b.back() == '\n') b.pop_back();
  write();
}

void TextLog::note(std::string_view t) { text(t); }

void TextLog::reopened(std::string_view note, double threshold) {
  std::string line(note);
  line += " (threshold ";
  append_f(line, threshold);
  line += "):";
  text(line);
}

void TextLog::on_step_begin(const asn::net::Network&, std::uint64_t step) {
  step_.clear();  // its memory was judged at the end of the last step
  step_ += "**** Time Step [";
  append_uint(step_, step);
  step_ += "]:\n";
  flows_at_ = step_.size();
  flow_count_ = 0;
}

void TextLog::on_flow(const asn::net::Network&, const asn::net::Flow& f) {
  ++flow_count_;
  if (flow_limit_ != 0 && flow_count_ > flow_limit_) {
    // Over the limit: none of this step's flows is listed, only counted.
    if (flow_count_ == flow_limit_ + 1) step_.resize(flows_at_);
    return;
  }
  flow_line(step_, f);
  // With no limit nothing is held back: a large step goes out in pieces.
  if (flow_limit_ == 0 && step_.size() >= kSpill) {
    sink_.put(step_);
    step_.clear();
  }
}

void TextLog::flows_omitted(std::uint64_t count, std::uint64_t limit) {
  step_.resize(flows_at_);
  step_ += flows_omitted_line(count, limit);
  step_ += '\n';
}

void TextLog::on_step_end(const asn::net::Network&, const asn::net::StepReport& r) {
  // The network's count: over every limit, the flows were counted, not heard.
  if (flow_limit_ != 0 && r.flows > flow_limit_) flows_omitted(r.flows, flow_limit_);
  // The header and the flows (held until the limit was known), then the
  // levels, which go out in pieces for a large network.
  sink_.put(step_);
  reset_buffer(step_);
  std::string& b = start();
  b += "Skills' activation level before decay:\n";
  levels(r.before);
  if (r.decayed) {
    b += "Skills' activation level after decay:\n";
    levels(r.after);
  } else {
    b += "Didn't need to decay skills' activation level this time.\n";
  }
  if (!r.selected.empty()) {
    angle(b += "skill ", r.selected) += " has been determined to be active.\n";
    b += "resetting threshold to ";
  } else {
    b += "lowering threshold to ";
  }
  append_f(b, r.threshold);
  b += '\n';
  sink_.lines(b);
  reset_buffer(buf_);
  flow_count_ = 0;
}

void TextLog::on_register_sensor(const asn::net::Network&, std::string_view p, std::string_view v) {
  angle(start() += "registered sensor ", p);
  angle(buf_ += " with value ", v) += '.';
  write();
}

void TextLog::on_sensor(const asn::net::Network& net, std::string_view p, std::string_view) {
  std::string& b = start();
  b += "the newly updated sensor looks like this:\n";
  b += net.describe_sensor(p);
  if (b.back() == '\n') b.pop_back();
  write();
}

void TextLog::on_amputate_sensor(const asn::net::Network&, std::string_view p) {
  angle(start() += "amputated sensor ", p) += " from the skill network.";
  write();
}

void TextLog::on_register_goal(const asn::net::Network&, std::string_view p, std::string_view v) {
  angle(start() += "registered goal ", p);
  angle(buf_ += " = ", v) += '.';
  write();
}

void TextLog::on_remove_goal(const asn::net::Network&, std::string_view p, std::string_view v) {
  angle(start() += "removed goal ", p);
  angle(buf_ += " = ", v) += '.';
  write();
}

void TextLog::on_register_skill(const asn::net::Network& net, std::string_view name) {
  auto s = net.skill(name);
  std::string& b = start();
  angle(b += "registered skill ", name) += '.';
  const std::pair<const asn::net::PvList*, const char*> lists[] = {
      {&s->condition, "sk_c"}, {&s->add, "sk_a"}, {&s->del, "sk_d"}};
  for (const auto& [l, tag] : lists) {
    for (const auto& pv : *l) {
      angle(b += "\nadded the skill ", name);
      angle(b += " and the pv ", pv.proposition);
      angle(b += " = ", pv.value);
      angle(b += " to sensor ", pv.proposition);
      b += "'s ";
      b += tag;
      b += " list.";
    }
  }
  write();
}

void TextLog::on_completed(const asn::net::Network&, std::string_view name, double, double reset,
                           int, int, int, int) {
  // The thesis printed a full reset as "0.0"; other values get "%f".
  angle(start() += "just reset skill ", name) += "'s activation level to ";
  if (reset == 0.0) buf_ += "0.0";
  else append_f(buf_, reset);
  write();
}

void TextLog::on_disabled(const asn::net::Network&, std::string_view name) {
  angle(start() += "marked skill ", name) += " as disabled.";
  write();
}

void TextLog::on_enabled(const asn::net::Network&, std::string_view name) {
  angle(start() += "marked skill ", name) += " as enabled.";
  write();
}

void TextLog::on_amputated(const asn::net::Network&, std::string_view name) {
  angle(start() += "amputated skill ", name) += " from the skill network.";
  write();
}

void TextLog::on_param(const asn::net::Network&, std::string_view name, std::string_view value) {
  std::string& b = start();
  b += "set parameter ";
  b += name;
  b += " to ";
  b += value;
  b += '.';
  write();
}

void TextLog::on_follower(const asn::net::Network&, std::string_view from, std::string_view to,
                          double w) {
  angle(start() += "added follower link from skill ", from);
  angle(buf_ += " to skill ", to) += " with weight ";
  buf_ += asn::net::format_number(w);
  buf_ += '.';
  write();
}

void TextLog::on_weight(const asn::net::Network&, std::string_view kind, std::string_view name,
                        double w) {
  std::string& b = start();
  b += "set the weight of ";
  b += kind;
  angle(b += ' ', name) += " to ";
  b += asn::net::format_number(w);
  b += '.';
  write();
}

}  // namespace asn::logs
