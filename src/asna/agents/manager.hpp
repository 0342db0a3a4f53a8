#pragma once
// Everything asna knows about its agents, kept with the main interpreter (Tcl assoc data):
// the agents by handle, one registry connection per registry shared by all its agents through
// tags, and the message history. When a registry's connection breaks, the manager reaches
// the registry again through the daemon and registers its agents again, as they are now.
#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <tcl.h>

#include "agent.hpp"
#include "link.hpp"
#include "message_history.hpp"
#include "reconnection.hpp"

namespace asna {

inline constexpr std::size_t kHistoryLimit = 10000;
// How many gone agents asna keeps whole (why they went, what they registered); older
// ones are freed, so agents made and killed for hours do not grow asna without bound.
inline constexpr std::size_t kGoneKept = 256;

// Held while a reconnection's registrations wait for their answers, whose handlers hold their
// agents: no gone agent is freed meanwhile.
struct AgentsInUse {
    AgentsInUse();
    ~AgentsInUse();
    AgentsInUse(const AgentsInUse&) = delete;
    AgentsInUse& operator=(const AgentsInUse&) = delete;
};

// How long asna tries to reach a lost registry again, unless ::asna::reconnect_seconds says.
inline constexpr double kDefaultReconnectSeconds = 30;

class Manager {
public:
    explicit Manager(Tcl_Interp* interp);
    ~Manager();
    Manager(const Manager&) = delete;
    Manager& operator=(const Manager&) = delete;

    // The manager of a main interpreter (created by register_agent_commands), or nullptr.
    static Manager* of(Tcl_Interp* interp);
    Tcl_Interp* interp() const { return interp_; }

    // The connection to registry `name` known to the daemon at host:port: the one already
    // open, or a new one (asking the daemon where the registry is, starting the daemon first
    // if it is local and silent). nullptr, with the reason in interp's result, on failure.
    std::shared_ptr<Link> registry_link(const std::string& host, std::uint16_t port,
                                        const std::string& name);

    // A new agent on link with a fresh handle and tag; it is not registered yet.
    Agent& add(Role role, const std::string& registry, std::shared_ptr<Link> link);
    // Forgets an agent whose registration failed (it never reached the registry's tables).
    void discard(Agent& a);

    // The live agent named by handle, or nullptr with a message in interp's result.
    Agent* find(Tcl_Interp* interp, Tcl_Obj* handle);
    // The same, gone agents included (their history stays), as long as they are kept.
    Agent* any(Tcl_Interp* interp, Tcl_Obj* handle);
    // Whether handle names an agent ever made here, kept or freed; if not, says so in interp.
    bool made(Tcl_Interp* interp, Tcl_Obj* handle);
    // Agents held, live and gone (at most kGoneKept gone ones, and those still pinned).
    std::size_t held() const { return agents_.size(); }
    std::vector<const Agent*> live() const;
    // The live agents on link, oldest first.
    std::vector<Agent*> on_link(const Link* link);
    // Whether tag on link was an agent the registry lets go (Agent::let_go), among the gone
    // agents kept.
    bool let_go(const Link* link, std::uint32_t tag) const;

    // Marks an agent as unusable, deleting its interpreter.
    void retire(Agent& a, const std::string& why);
    // Ends a registered agent: it unregisters (or its connection closes, when no other agent
    // uses it), so the registry amputates it at once; then it is retired. With unregister false
    // the registry has let it go already (an ASNR-unregister sent through ASNA-send).
    void kill(Agent& a, const std::string& why, bool unregister = true);

    // A setting the registry of from accepted through ASNA-send (a parameter, a weight, a
    // follower, an agent disabled, spreading started), sent again after the agents to a
    // registry that restarted. One with the same key takes its place; an empty command only
    // forgets the key (spreading stopped, an agent enabled).
    void remember_setting(const Agent& from, const std::string& key, const std::string& command);

    MessageHistory& history() { return history_; }

private:
    // One registry as asna reaches it: through which daemon, its connection, and while that
    // is lost, the attempt to reach it again.
    struct Registry {
        std::string daemon_host;
        std::uint16_t daemon_port = 0;
        std::string name;
        std::shared_ptr<Link> link;
        std::uint32_t last_tag = 0;
        std::shared_ptr<Reconnection> reconnection;
        std::string lost;  // "connection to registry NAME lost: WHY"
        std::chrono::steady_clock::time_point lost_at;
        std::chrono::steady_clock::time_point back_by;  // when waiting for it ends
        struct Setting {
            std::string key;
            std::string command;
            const Agent* from;  // nullptr once that agent, gone, is freed
        };
        std::vector<Setting> settings;  // in the order they were first made
    };
    struct Replay;

    void attach(const std::shared_ptr<Link>& link, const std::string& key);
    void on_message(Link* link, const appcom::Frame& f);
    void on_close(Link* link, const std::string& key, const std::string& why);
    void resume(const std::string& key, std::shared_ptr<Link> link);
    void replayed(Agent& a, const std::shared_ptr<Replay>& replay, bool registration,
                  const std::string& what, const appcom::Frame* reply);
    void give_up(const std::string& key, const std::string& why);
    double reconnect_seconds();
    void record(Link* link, const appcom::Frame& f, bool sent);
    // Frees the oldest gone agents beyond kGoneKept, but those pinned (and all of them while
    // a reconnection's registrations are answered).
    void forget_gone();
    Agent* by_tag(Link* link, std::uint32_t tag);

    Tcl_Interp* interp_;
    std::map<unsigned, std::unique_ptr<Agent>> agents_;  // by handle number, oldest first
    std::map<std::pair<Link*, std::uint32_t>, Agent*> tags_;
    std::map<std::string, Registry> registries_;  // by "host:port/registry"
    unsigned next_handle_ = 1;
    std::deque<unsigned> gone_;  // gone agents' numbers, in the order they went
    MessageHistory history_{kHistoryLimit};
};

// Registry messages to an agent (agent_messages.cpp): the fixed set, nothing else runs.
void handle_agent_message(Manager& m, Agent* a, Link& link, const appcom::Frame& f);
// Sends a registry-side command from the agent with this tag, and does not wait for the answer
// (ASNR-unregister for a killed agent, ASNR-stop-spreading after Ctrl-C).
void send_unawaited(Link& link, std::uint32_t tag, const std::string& command);

}  // namespace asna
