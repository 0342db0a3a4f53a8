// The human log in the 1991 registry's style (docs/logs.md):
//   **** Time Step [11]:
//   sending [5.000000] activation to skill <flexion-reflex> from sensor <tap-on-foot>.
//   Skills' activation level before decay:
//   skill <flexion-reflex> = 5.000000
//   Didn't need to decay skills' activation level this time.
//   lowering threshold to 14.121477
#pragma once

#include <cstdint>
#include <cstdio>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

#include "asn/logs/sink.hpp"
#include "asn/network/observer.hpp"

namespace asn::logs {

class TextLog : public asn::net::Observer {
 public:
  explicit TextLog(std::FILE* file) : sink_(file) {}
  explicit TextLog(std::ostream& out) : sink_(out) {}
  // Off: lines stay in the stream's buffer until its owner flushes it.
  void flush_each_line(bool on) { sink_.flush_each_line(on); }
  // A step with more flows than `limit` lists none of them; one line says
  // how many there were instead (flows_omitted_line). 0 = no limit. From
  // the next step on.
  void set_flow_limit(std::uint64_t limit) { flow_limit_ = limit; }

  // Lines the dispatcher writes itself.
  void command(std::string_view text);  // "Evaluating command: <text>"
  void note(std::string_view text);     // any other line, as given
  // The first line of a log opened again mid-run: "<note> (threshold %f):"
  // (the JSONL trace's "reopened" record holds the note and the threshold).
  void reopened(std::string_view note, double threshold);
  // In place of a step's flow lines when it had `count` flows, more than
  // `limit` (what asn-log writes for a trace's "flows_omitted").
  void flows_omitted(std::uint64_t count, std::uint64_t limit);

  void on_step_begin(const asn::net::Network& net, std::uint64_t step) override;
  void on_flow(const asn::net::Network& net, const asn::net::Flow& flow) override;
  std::uint64_t flow_limit() const override { return flow_limit_; }
  void on_step_end(const asn::net::Network& net, const asn::net::StepReport& report) override;

  void on_register_sensor(const asn::net::Network& net, std::string_view proposition,
                          std::string_view value) override;
  void on_sensor(const asn::net::Network& net, std::string_view proposition,
                 std::string_view value) override;
  void on_amputate_sensor(const asn::net::Network& net, std::string_view proposition) override;
  void on_register_goal(const asn::net::Network& net, std::string_view proposition,
                        std::string_view value) override;
  void on_remove_goal(const asn::net::Network& net, std::string_view proposition,
                      std::string_view value) override;
  void on_register_skill(const asn::net::Network& net, std::string_view name) override;
  void on_completed(const asn::net::Network& net, std::string_view name, double before,
                    double reset, int cur, int max, int true_count, int made) override;
  void on_disabled(const asn::net::Network& net, std::string_view name) override;
  void on_enabled(const asn::net::Network& net, std::string_view name) override;
  void on_amputated(const asn::net::Network& net, std::string_view name) override;
  void on_param(const asn::net::Network& net, std::string_view name,
                std::string_view value) override;
  void on_follower(const asn::net::Network& net, std::string_view from, std::string_view to,
                   double weight) override;
  void on_weight(const asn::net::Network& net, std::string_view kind, std::string_view name,
                 double weight) override;

 private:
  void text(std::string_view block);  // one or more lines
  std::string& start();               // buf_, emptied, for one event's lines
  void write();                       // buf_ plus a newline
  void levels(std::span<const asn::net::SkillLevel> ls);  // "skill <s> = %f" lines

  Sink sink_;
  std::string buf_;   // reused for every event, and for a step's levels
  std::string step_;  // the current step's header and flow lines, held until its end
  std::size_t flows_at_ = 0;       // where the flow lines begin in step_
  std::uint64_t flow_count_ = 0;   // the current step's flows heard so far
  std::uint64_t flow_limit_ = 0;
};

// The thesis' "%f" (six decimals).
std::string format_f(double v);
// The same, appended (std::to_chars' fixed form, which is printf's).
void append_f(std::string& out, double v);
// The line that stands for a step's flows when there were more than the limit.
std::string flows_omitted_line(std::uint64_t count, std::uint64_t limit);

}  // namespace asn::logs
