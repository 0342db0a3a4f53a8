// Fuzzes the registry's command path the way the server drives it: bytes
// go through appcom's parser, and every frame that comes out is evaluated
// as its source tag's role (a newcomer until the tag registers) against a
// fresh small network, with steps, answers, disabled-agent checks and lost
// connections in between. Beyond "does not crash" it checks that every
// refusal says why and that an agent registered under one role never
// answers to another.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "appcom/frame.hpp"
#include "appcom/parser.hpp"
#include "asn/dispatcher/outbox.hpp"
#include "asn/dispatcher/registry.hpp"

namespace {

using asn::reg::Agent;
using asn::reg::Caller;
using asn::reg::Role;

void check(bool ok) {
  if (!ok) std::abort();
}

// Where the registry's messages go: kept, so the fuzzer can answer them.
class Sent : public asn::reg::Outbox {
 public:
  struct Message {
    std::uint64_t agent;
    std::uint32_t seq;
  };
  std::uint32_t send(const Agent& agent, const std::string&, bool expect_reply) override {
    if (!expect_reply) return 0;
    if (++seq_ == 0) seq_ = 1;
    pending.push_back({agent.id, seq_});
    return seq_;
  }
  void forget(const Agent&) override {}
  std::string info() const override { return "127.0.0.1 1"; }
  void shutdown() override { stopped = true; }
  std::vector<Message> pending;
  bool stopped = false;

 private:
  std::uint32_t seq_ = 0;
};

void must(asn::reg::Registry& reg, const Caller& c, const char* script) {
  check(reg.evaluate(c, script).ok);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Sent out;
  asn::reg::Registry reg("fuzz", &out, nullptr);
  // The small network: a control agent (tag 1), a sensor (2), a goal (3), a skill (4).
  Caller c{Role::newcomer, 0, 1, 1};
  must(reg, c, "ASNR-register-unregistered-agent");
  c.role = Role::control;
  c.agent = reg.agent_at(1, 1)->id;
  must(reg, {Role::newcomer, 0, 1, 2}, "ASNR-register-sensor a F");
  must(reg, {Role::newcomer, 0, 1, 3}, "ASNR-register-goal g T");
  must(reg, {Role::newcomer, 0, 1, 4}, "ASNR-register-skill s {{a T}} {{g T}}");
  // Runaway loops in the input end fast. Set last: a busy machine must not
  // make the set-up itself run out of time.
  must(reg, c, "ASNR-set eval-time-limit 0.01");

  appcom::Parser parser(4096);
  std::vector<appcom::Frame> frames;
  parser.feed(reinterpret_cast<const char*>(data), size, frames);
  auto now = asn::reg::Clock::now();
  for (const appcom::Frame& f : frames) {
    // Frames from peer 1 or 2 (the destination's low bit), as the server would see them.
    Caller who;
    who.peer = 1 + (f.destination & 1);
    who.tag = f.source;
    if ((f.destination & 0xfe) == 0xd0) {
      who.role = Role::daemon;
    } else if (Agent* a = reg.agent_at(who.peer, who.tag)) {
      who.role = a->role;
      who.agent = a->id;
    } else {
      who.role = Role::newcomer;
    }
    Role before = who.role;
    asn::reg::Outcome r = reg.evaluate(who, f.payload);
    check(r.ok || !r.text.empty());  // a refusal always says why
    if (before != Role::newcomer && before != Role::daemon) {
      Agent* a = reg.agent_at(who.peer, who.tag);
      check(!a || a->role == before);  // evaluating never changes who an agent is
    }
    // Between messages, what the server does between messages.
    for (int i = 0; i < 3 && reg.wants_step(); ++i) reg.step();
    if (f.has(appcom::kReply)) {
      for (const Sent::Message& m : out.pending) reg.answered(m.agent, m.seq, f.has(appcom::kError), f.payload);
      out.pending.clear();
    }
    if (f.has(appcom::kBlocking)) {
      now += std::chrono::seconds(30);
      reg.check_disabled(now);
    }
    if (f.has(appcom::kError) && !f.has(appcom::kReply)) reg.peer_lost(who.peer, "fuzzed connection loss");
  }
  return 0;
}
