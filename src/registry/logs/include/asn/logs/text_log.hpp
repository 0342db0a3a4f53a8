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

  // Lines the dispatcher writes itself.
  void command(std::string_view text);  // "Evaluating command: <text>"
  void note(std::string_view text);     // any other line, as given

  void on_step_begin(const asn::net::Network& net, std::uint64_t step) override;
  void on_flow(const asn::net::Network& net, const asn::net::Flow& flow) override;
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
  void text(const std::string& block);  // one or more lines
  Sink sink_;
};

// The thesis' "%f" (six decimals).
std::string format_f(double v);

}  // namespace asn::logs
