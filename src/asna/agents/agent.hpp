#pragma once
// One agent hosted by asna: its role, what it registered, its registry connection and tag, and
// its own Tcl interpreter (a child of asna's main interpreter, named after the handle, created
// the first time the agent runs a script or ASNA-interp asks for it: a Tcl interpreter costs
// milliseconds and hundreds of KiB, and most sensors and goals never run one). What it
// registered is kept as it is now, so a restarted registry can be given the agent again.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include <tcl.h>

#include "link.hpp"

namespace asna {

enum class Role { sensor, goal, skill, unregistered };
const char* role_name(Role r);

struct Agent {
    std::string handle;  // "agent3"
    Role role = Role::unregistered;
    std::string registry;  // the registry's name
    std::shared_ptr<Link> link;
    std::uint32_t tag = 0;
    std::string proposition;  // sensor and goal
    std::string value;        // sensor and goal: the value registered or last set
    std::uint64_t values_sent = 0;  // sensor: values ASNA-set-sensor has sent, in order
    std::uint64_t value_sent = 0;   // sensor: which of them value is (0: the registered one)
    bool withdrawn = false;   // goal: ASNR-withdraw-goal was sent
    std::string skill;        // skill: its name
    std::string lists[3];     // skill: condition, add and delete lists, as plain lists of pairs
    int max_invocations = -1; // skill: -max-invocations, or the registry's default
    std::string body;         // skill: run on ASNA-execute
    bool executing = false;   // skill: told to execute, completion not reported yet
    int completions_lost = 0;  // skill: executions whose registry died before they completed
    std::string on_tick;      // unregistered: run on ASNA-tick (subscribes to ticks)
    bool ticks = false;       // subscribed to ticks
    Tcl_Interp* owner = nullptr;   // asna's main interpreter, the parent of interp
    Tcl_Interp* interp = nullptr;  // created on first use (agent_interp.hpp)
    bool disabled = false;
    unsigned long ignored = 0;  // registry messages ignored while disabled
    std::string gone;  // why the agent no longer works (killed, amputated, connection lost)
    bool gone_with_connection = false;  // retired because its registry's connection broke
    // The registry lets the agent go, or has let it go: an ASNR-unregister from it is on its way
    // (ASNA-kill, or ASNA-send while leaving is set), or the registry amputated it. A message it
    // sent the agent before it read the ASNR-unregister is not the agent's any more.
    bool let_go = false;
    bool leaving = false;  // an ASNR-unregister sent through ASNA-send waits for its answer
    int pins = 0;      // code that holds the agent while Tcl runs (AgentPin): it is not freed
    // Its registry's connection broke and asna is reaching the registry again; commands on it
    // wait until then (at the latest until back_by).
    bool reconnecting = false;
    std::chrono::steady_clock::time_point back_by;

    // "agent3 (sensor door-is-open)", for messages.
    std::string describe() const;
};

// Held while code keeps one agent across Tcl code it runs or waits on (the agent's script, a
// command waiting for the registry's answer): that agent, gone meanwhile, is not freed.
struct AgentPin {
    explicit AgentPin(Agent& a) : agent(a) { ++agent.pins; }
    ~AgentPin() { --agent.pins; }
    AgentPin(const AgentPin&) = delete;
    AgentPin& operator=(const AgentPin&) = delete;
    Agent& agent;
};

}  // namespace asna
