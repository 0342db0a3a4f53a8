// The machine-readable trace: one JSON object per line (docs/logs.md).
//   {"type":"step","step":N,"before":{...},"after":{...}|null,
//    "selected":"skill"|null,"threshold":x,"flows":[...]}
// (or "flows_omitted":N,"flow_limit":L when a step had more flows than the
// limit) plus event records, each with "step" = the last completed step.
#pragma once

#include <cstdint>
#include <cstdio>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

#include "asn/logs/sink.hpp"
#include "asn/logs/skill_keys.hpp"
#include "asn/network/observer.hpp"

namespace asn::logs {

struct JsonlOptions {
  // Each step record carries "flows":[{"from","to","kind","amount","via"}...]
  bool flows = true;
  // A step with more flows than this lists none of them: its record carries
  // "flows_omitted":N,"flow_limit":L instead of "flows". 0 = no limit.
  std::uint64_t flow_limit = 0;
};

class JsonlLog : public asn::net::Observer {
 public:
  explicit JsonlLog(std::FILE* file, JsonlOptions opt = {}) : sink_(file), opt_(opt) {}
  explicit JsonlLog(std::ostream& out, JsonlOptions opt = {}) : sink_(out), opt_(opt) {}
  // Off: lines stay in the stream's buffer until its owner flushes it.
  void flush_each_line(bool on) { sink_.flush_each_line(on); }
  // From the next step on.
  void set_flow_limit(std::uint64_t limit) { opt_.flow_limit = limit; }

  // {"type":"command","step":N,"command":text} for the dispatcher.
  void command(const asn::net::Network& net, std::string_view text);

  void on_step_begin(const asn::net::Network& net, std::uint64_t step) override;
  void on_flow(const asn::net::Network& net, const asn::net::Flow& flow) override;
  bool wants_flows() const override { return opt_.flows; }
  std::uint64_t flow_limit() const override { return opt_.flow_limit; }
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
  void finish();  // closes line_'s record and writes it
  void levels(std::span<const asn::net::SkillLevel> ls);

  Sink sink_;
  JsonlOptions opt_;
  std::string flows_;          // the current step's flow array, built as flows arrive
  std::uint64_t flow_count_ = 0;  // the current step's flows heard so far
  std::string line_;           // reused buffer
  SkillKeys keys_;
};

}  // namespace asn::logs
