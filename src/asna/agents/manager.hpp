#pragma once
// Everything asna knows about its agents, kept with the main interpreter (Tcl assoc data):
// the agents by handle, one registry connection per registry shared by all its agents through
// tags, and the message history.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <tcl.h>

#include "agent.hpp"
#include "link.hpp"
#include "message_history.hpp"

namespace asna {

inline constexpr std::size_t kHistoryLimit = 10000;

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
    std::vector<const Agent*> live() const;

    // Marks an agent as unusable, deleting its interpreter.
    void retire(Agent& a, const std::string& why);

    MessageHistory& history() { return history_; }

private:
    void attach(const std::shared_ptr<Link>& link, const std::string& registry);
    void on_message(Link* link, const appcom::Frame& f);
    void on_close(Link* link, const std::string& why);
    void record(Link* link, const appcom::Frame& f, bool sent);
    Agent* by_tag(Link* link, std::uint32_t tag);

    Tcl_Interp* interp_;
    std::map<unsigned, std::unique_ptr<Agent>> agents_;  // by handle number, oldest first
    std::map<std::pair<Link*, std::uint32_t>, Agent*> tags_;
    std::map<std::string, std::shared_ptr<Link>> links_;  // "host:port/registry"
    std::map<Link*, std::uint32_t> next_tag_;
    unsigned next_handle_ = 1;
    MessageHistory history_{kHistoryLimit};
};

// Registry messages to an agent (agent_messages.cpp): the fixed set, nothing else runs.
void handle_agent_message(Manager& m, Agent* a, Link& link, const appcom::Frame& f);

}  // namespace asna
