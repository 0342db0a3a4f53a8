// The parts of the Appendix A inner loop that belong to the registry
// itself: the step with its execute and tick messages, and the checks for
// disabled and dead agents.
#include <algorithm>
#include <cerrno>
#include <cstdio>

#include "asn/dispatcher/registry.hpp"
#include "asn/network/params.hpp"

namespace asn::reg {

bool Registry::wants_step() const {
  return spreading() && (!tunables_.lockstep || step_waiting_.empty());
}

void Registry::step() {
  errno = 0;
  asn::net::StepResult r = net_.step();
  if (!r.selected.empty()) send_execute(r.selected, r.step);
  send_ticks(r.step);
  // A script's logs take each line as it comes: a failed write is seen at the step it cut.
  if (script_mode()) watch_writes();
}

void Registry::expect(Agent& a, std::uint32_t seq, bool step_message, bool execute, bool tick) {
  if (seq == 0) return;
  a.waiting.push_back({seq, Clock::now(), execute, tick});
  if (step_message) step_waiting_.insert({a.id, seq});
}

void Registry::send_execute(const std::string& skill, std::uint64_t step) {
  record("execute", json_field("skill", skill));
  if (script_mode()) return;  // a script's skills have no agents: the script completes them
  Agent* a = agent_named(Role::skill, skill);
  if (!a || !outbox_) {
    note("skill <" + skill + "> has no agent: ASNA-execute " + std::to_string(step) +
         " is sent nowhere");
    return;
  }
  expect(*a, outbox_->send(*a, "ASNA-execute " + std::to_string(step), true), true, true);
}

// A subscriber still busy with an earlier tick is not sent this one: it is told the step
// reached when it has answered, so one that is slower than the steps owes one tick, not a
// queue that grows with every step (in lockstep the next step waits for the answer anyway).
void Registry::send_ticks(std::uint64_t step) {
  if (!outbox_) return;
  const std::string tick = "ASNA-tick " + std::to_string(step);
  for (auto& [id, a] : agents_) {
    if (!a.ticks) continue;
    auto owed = [](const Agent::Waiting& w) { return w.tick; };
    if (std::any_of(a.waiting.begin(), a.waiting.end(), owed)) continue;
    expect(a, outbox_->send(a, tick, true), true, false, true);
  }
}

void Registry::answered(std::uint64_t id, std::uint32_t seq, bool error, const std::string& text) {
  Agent* a = agent(id);
  if (!a) return;
  auto w = std::find_if(a->waiting.begin(), a->waiting.end(),
                        [seq](const Agent::Waiting& x) { return x.seq == seq; });
  if (w == a->waiting.end()) return;  // a late answer to a forgotten message
  const bool execute = w->execute;
  a->waiting.erase(w);
  step_waiting_.erase({id, seq});
  a->misses = 0;
  if (error) note("agent <" + a->log_name() + "> answered with an error: " + text);
  if (error && execute) execution_failed(*a, "its ASNA-execute was answered with an error");
  if (a->disabled) {
    a->disabled = false;
    note("agent <" + a->log_name() + "> has responded again - marking it enabled");
    record("enabled-agent", json_field("agent", a->label()));
    if (a->role == Role::skill && !a->held_disabled) net_.enable(a->name);
  }
}

// One check is one miss, however many messages went unanswered since the last one: an agent
// that stopped reading while spreading sent it a tick every step is a few missed checks, not
// tens of thousands of misses (and log lines) at once.
void Registry::check_disabled(Clock::time_point now) {
  const auto timeout = std::chrono::duration<double>(tunables_.ping_timeout);
  std::vector<std::uint64_t> dead;
  for (auto& [id, a] : agents_) {
    if (a.peer == 0) continue;
    std::size_t stale = 0;
    bool lost_execute = false;
    Clock::time_point oldest = now;
    for (auto it = a.waiting.begin(); it != a.waiting.end();) {
      if (now - it->sent < timeout) {
        ++it;
        continue;
      }
      oldest = std::min(oldest, it->sent);
      ++stale;
      if (it->execute) lost_execute = true;
      step_waiting_.erase({a.id, it->seq});
      it = a.waiting.erase(it);
    }
    if (stale > 0) {
      ++a.misses;
      char secs[32];
      std::snprintf(secs, sizeof secs, "%.1f", std::chrono::duration<double>(now - oldest).count());
      const std::string who = a.log_name();
      std::string what = "a message sent " + std::string(secs) + " seconds ago";
      if (stale > 1) what += " (and " + std::to_string(stale - 1) + " more)";
      if (!a.disabled) {
        a.disabled = true;
        note("agent <" + who + "> has not responded to " + what + " - marking it disabled");
        record("disabled-agent", json_field("agent", a.label()));
        if (a.role == Role::skill) {
          // A skill ASNR-disable disabled stays so when its agent answers again.
          const auto info = net_.skill(a.name);
          a.held_disabled = info && info->disabled;
          net_.disable(a.name);
        }
      } else {
        note("agent <" + who + "> has not responded to " + what + " (" +
             std::to_string(a.misses) + " of " + std::to_string(tunables_.ping_misses) +
             " misses)");
      }
      if (lost_execute) {
        execution_failed(a, "its ASNA-execute was not answered within the ping-timeout (" +
                                asn::net::format_number(tunables_.ping_timeout) + " s)");
      }
    }
    if (a.misses >= tunables_.ping_misses) {
      dead.push_back(a.id);
    } else if (a.waiting.empty() && outbox_) {
      expect(a, outbox_->send(a, "ASNA-ping", true), false);
    }
  }
  for (std::uint64_t id : dead) {
    amputate_agent(id, "missed " + std::to_string(tunables_.ping_misses) + " checks in a row");
  }
}

void Registry::execution_failed(Agent& a, const std::string& why) {
  const auto info = net_.skill(a.name);
  if (a.role != Role::skill || !info || !info->executing) return;
  note("skill <" + a.name + "> did not execute: " + why + "; its execution ends as a completion would");
  record("execute-failed", json_field("skill", a.name) + json_field("reason", why));
  net_.complete(a.name);
  execution_ended(a, "ended at step " + std::to_string(net_.steps()) + ": " + why);
}

std::string Registry::how_ended(const Agent& a) const {
  auto it = ended_.find(a.id);
  return it == ended_.end() ? std::string() : it->second;
}

void Registry::peer_lost(std::uint64_t peer, const std::string& reason) {
  std::vector<std::uint64_t> ids;
  for (const auto& [id, a] : agents_) {
    if (a.peer == peer) ids.push_back(id);
  }
  // Nothing more comes from that connection: its tags are not remembered.
  std::erase_if(gone_tags_, [peer](const auto& kv) { return kv.first.first == peer; });
  lost_peer_ = peer;
  for (std::uint64_t id : ids) amputate_agent(id, reason);
  lost_peer_ = 0;
}

void Registry::remember_gone(const Agent& a, const std::string& reason) {
  const std::pair<std::uint64_t, std::uint32_t> key{a.peer, a.tag};
  gone_tags_[key] = GoneTag{++gone_serial_, a.label() + ", was amputated: " + reason};
  gone_order_.push_back({key, gone_serial_});
  while (gone_order_.size() > kGoneTags) {
    const auto [old, serial] = gone_order_.front();
    gone_order_.pop_front();
    if (auto it = gone_tags_.find(old); it != gone_tags_.end() && it->second.serial == serial) gone_tags_.erase(it);
  }
}

void Registry::amputate_agent(std::uint64_t id, const std::string& reason, bool tell) {
  Agent* a = agent(id);
  if (!a) return;
  const std::string who = a->log_name();
  note("amputating agent <" + who + ">: " + reason);
  record("amputated-agent", json_field("agent", a->label()) + json_field("reason", reason));
  if (a->role == Role::skill && net_.has_skill(a->name)) net_.amputate(a->name);
  if (a->role == Role::sensor) net_.amputate_sensor(a->name);
  release_goal(*a);
  if (tell && outbox_ && a->peer != 0) {
    outbox_->send(*a, "ASNA-amputated {" + reason + "}", false);
  }
  if (a->peer != 0 && a->peer != lost_peer_) remember_gone(*a, reason);
  forget_agent(*a);
  if (agents_.empty() && !script_mode()) end_run();
}

void Registry::forget_agent(Agent& a) {
  for (const auto& w : a.waiting) step_waiting_.erase({a.id, w.seq});
  by_tag_.erase({a.peer, a.tag});
  if (auto n = agents_on_peer_.find(a.peer); n != agents_on_peer_.end() && --n->second == 0)
    agents_on_peer_.erase(n);
  if (a.role == Role::skill) skills_.erase(a.name);
  if (a.role == Role::sensor) sensors_.erase(a.name);
  ended_.erase(a.id);
  Agent copy = std::move(a);
  agents_.erase(copy.id);
  if (outbox_ && copy.peer != 0) outbox_->forget(copy);
}

}  // namespace asn::reg
