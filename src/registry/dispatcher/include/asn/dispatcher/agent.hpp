// An agent as the registry knows it: who it is (its role and the name it
// registered), where it lives (a connection and a tag on it) and how well it
// answers (the disabled/amputation bookkeeping).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace asn::reg {

// The roles a message can come from. Each has its own safe interpreter.
enum class Role {
  newcomer,  // a tag that has not registered yet: only ASNR-register-*
  daemon,    // the asnd channel
  control,   // an unregistered agent
  goal,
  sensor,
  skill,
  script,    // asnr --script: every registry-side command
};

std::string_view to_string(Role r);

using Clock = std::chrono::steady_clock;

struct Agent {
  std::uint64_t id = 0;
  Role role = Role::control;
  std::string name;   // skill name, sensor proposition, goal proposition; "" for control
  std::string value;  // a goal's value (sensors' values live in the network)
  std::uint64_t peer = 0;  // connection id; 0 = declared by a script, no channel
  std::uint32_t tag = 0;
  bool disabled = false;   // stopped answering (skills are also disabled in the network)
  bool held_disabled = false;  // a skill ASNR-disable disabled, before or while it stopped answering
  bool ticks = false;      // subscribed to ASNA-tick
  int misses = 0;          // unanswered messages since it last answered
  // Every message sent to it that expects an answer, oldest first: rarely
  // more than one, so a vector (no allocation while empty, none per entry).
  struct Waiting {
    std::uint32_t seq;
    Clock::time_point sent;
    bool execute = false;  // an ASNA-execute: its skill executes until this is answered well
    bool tick = false;     // an ASNA-tick: no other is sent until this one is answered
  };
  std::vector<Waiting> waiting;

  // "skill <walk-to-door>", "sensor <tap-on-foot>", "goal <door-is-open T>", "control agent 7"
  std::string label() const;
  // What the text log's agent lines put in <angle brackets>: a skill's name,
  // a sensor's proposition, a goal's "proposition value" (so a sensor and a
  // goal on one proposition read apart), "control-TAG".
  std::string log_name() const;
};

}  // namespace asn::reg
