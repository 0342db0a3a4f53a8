#include "manager.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

#include "appcom/endpoint.hpp"
#include "asna/agents.hpp"
#include "asna/completion.hpp"
#include "asna/wait.hpp"
#include "client_secret.hpp"
#include "command_support.hpp"
#include "daemon_client.hpp"

namespace asna {
namespace {

constexpr const char* kAssocKey = "asna::agents";
constexpr std::chrono::milliseconds kRegistryConnectTimeout{3000};

// Live managers, for the completion source (which outlives any one interpreter).
std::set<Manager*>& managers() {
    static std::set<Manager*> all;
    return all;
}

std::vector<std::string> completion_words() {
    std::vector<std::string> words;
    for (const Manager* m : managers()) {
        for (const Agent* a : m->live()) {
            words.push_back(a->handle);
            if (!a->proposition.empty()) words.push_back(a->proposition);
            if (!a->skill.empty()) words.push_back(a->skill);
        }
    }
    return words;
}

void delete_manager(ClientData data, Tcl_Interp*) { delete static_cast<Manager*>(data); }

// Agent interpreters are children of the main one and preserved, so whichever of the two is
// deleted first, the other side never touches freed memory.
void release_interp(Agent& a) {
    if (a.interp == nullptr) return;
    if (!Tcl_InterpDeleted(a.interp)) Tcl_DeleteInterp(a.interp);
    Tcl_Release(a.interp);
    a.interp = nullptr;
}

int agents_in_use = 0;

// The number N of a handle "agentN", or 0.
unsigned handle_number(const std::string& h) {
    const bool numbered = h.rfind("agent", 0) == 0 && h.size() > 5 && h.size() < 15 &&
                          h.find_first_not_of("0123456789", 5) == std::string::npos;
    return numbered ? static_cast<unsigned>(std::stoul(h.substr(5))) : 0;
}

double now_seconds() {
    using namespace std::chrono;
    return duration<double>(system_clock::now().time_since_epoch()).count();
}

}  // namespace

AgentsInUse::AgentsInUse() { ++agents_in_use; }
AgentsInUse::~AgentsInUse() { --agents_in_use; }

Manager::Manager(Tcl_Interp* interp) : interp_(interp) {
    static const bool source_added = [] {
        Completion::add_source(completion_words);
        return true;
    }();
    (void)source_added;
    managers().insert(this);
    Tcl_SetAssocData(interp, kAssocKey, delete_manager, this);
}

Manager::~Manager() {
    managers().erase(this);
    for (auto& [n, a] : agents_) release_interp(*a);
    for (auto& [key, r] : registries_) {
        r.reconnection.reset();
        if (!r.link) continue;
        r.link->detach();
        r.link->close("asna is exiting");
    }
}

Manager* Manager::of(Tcl_Interp* interp) {
    return static_cast<Manager*>(Tcl_GetAssocData(interp, kAssocKey, nullptr));
}

std::size_t agents_held(Tcl_Interp* interp) {
    const Manager* m = Manager::of(interp);
    return m != nullptr ? m->held() : 0;
}

std::shared_ptr<Link> Manager::registry_link(const std::string& host, std::uint16_t port,
                                             const std::string& name) {
    const std::string key = appcom::format_endpoint(host, port) + "/" + name;
    auto it = registries_.find(key);
    if (it != registries_.end() && it->second.reconnection) {
        // A new agent for a registry being reached again waits for it, as its agents do.
        auto back = [this, &key] { return !registries_.at(key).reconnection; };
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            it->second.back_by - std::chrono::steady_clock::now());
        if (wait_until(interp_, back, std::max(left, std::chrono::milliseconds(0)),
                       "registry " + name + " to come back") != TCL_OK) {
            return nullptr;
        }
        it = registries_.find(key);
    }
    if (it != registries_.end() && it->second.link && !it->second.link->closed()) return it->second.link;

    std::string rhost;
    std::uint16_t rport = 0;
    if (locate_registry(interp_, host, port, name, rhost, rport) != TCL_OK) return nullptr;
    std::string why;
    auto link = Link::open(rhost, rport, client_secret(), kRegistryConnectTimeout, why);
    if (!link) {
        const std::string m = "cannot reach registry " + name + " at " +
                              appcom::format_endpoint(rhost, rport) + ": " + why;
        Tcl_SetObjResult(interp_, Tcl_NewStringObj(m.c_str(), -1));
        Tcl_SetErrorCode(interp_, "ASNA", "REGISTRY", nullptr);
        return nullptr;
    }
    Registry& r = registries_[key];
    r.daemon_host = host;
    r.daemon_port = port;
    r.name = name;
    r.link = link;
    r.last_tag = 0;
    attach(link, key);
    return link;
}

void Manager::attach(const std::shared_ptr<Link>& link, const std::string& key) {
    Link* raw = link.get();
    link->on_message([this, raw](const appcom::Frame& f) { on_message(raw, f); });
    link->on_close([this, raw, key](const std::string& why) { on_close(raw, key, why); });
    link->observe([this, raw](const appcom::Frame& f, bool sent) { record(raw, f, sent); });
}

Agent& Manager::add(Role role, const std::string& registry, std::shared_ptr<Link> link) {
    forget_gone();
    const unsigned n = next_handle_++;
    auto a = std::make_unique<Agent>();
    a->handle = "agent" + std::to_string(n);
    a->role = role;
    a->registry = registry;
    a->owner = interp_;
    for (auto& [key, r] : registries_) {
        if (r.link == link) a->tag = ++r.last_tag;
    }
    a->link = std::move(link);
    Agent& ref = *a;
    tags_[{ref.link.get(), ref.tag}] = &ref;
    agents_[n] = std::move(a);
    return ref;
}

void Manager::discard(Agent& a) {
    retire(a, "its registration failed");
}

void Manager::retire(Agent& a, const std::string& why) {
    if (!a.gone.empty()) return;
    a.gone = why;
    a.reconnecting = false;
    tags_.erase({a.link.get(), a.tag});
    // The structure stays (a body may still be running in it); only the interpreter goes.
    release_interp(a);
    gone_.push_back(handle_number(a.handle));
}

void Manager::forget_gone() {
    if (agents_in_use > 0) return;
    for (auto g = gone_.begin(); g != gone_.end() && gone_.size() > kGoneKept;) {
        auto it = agents_.find(*g);
        if (it != agents_.end() && it->second->pins > 0) {
            ++g;  // a script of its own, or a command on it, still runs
            continue;
        }
        g = gone_.erase(g);
        if (it == agents_.end()) continue;
        for (auto& [key, r] : registries_) {
            for (Registry::Setting& s : r.settings) {
                if (s.from == it->second.get()) s.from = nullptr;
            }
        }
        agents_.erase(it);
    }
}

void Manager::kill(Agent& a, const std::string& why, bool unregister) {
    if (!a.gone.empty()) return;
    a.let_go = true;
    auto link = a.link;
    bool shared = false;
    for (const Agent* other : live()) shared = shared || (other != &a && other->link == link);
    // Sent while the tag is still the agent's, so its history has it under its handle.
    if (unregister && shared && !link->closed()) send_unawaited(*link, a.tag, "ASNR-unregister");
    retire(a, why);
    if (!shared) link->close("its last agent is gone: " + why);
}

void Manager::remember_setting(const Agent& from, const std::string& key, const std::string& command) {
    for (auto& [k, r] : registries_) {
        if (r.link != from.link) continue;
        auto& all = r.settings;
        auto it = std::find_if(all.begin(), all.end(), [&](const Registry::Setting& s) { return s.key == key; });
        if (command.empty()) {
            if (it != all.end()) all.erase(it);
        } else if (it != all.end()) {
            *it = {key, command, &from};  // in its first place: followers keep their order
        } else {
            all.push_back({key, command, &from});
        }
        return;
    }
}

Agent* Manager::any(Tcl_Interp* interp, Tcl_Obj* handle) {
    const std::string h = Tcl_GetString(handle);
    // Handles are "agentN": look N up rather than comparing every handle.
    const unsigned n = handle_number(h);
    auto it = n > 0 ? agents_.find(n) : agents_.end();
    if (it != agents_.end() && it->second->handle == h) return it->second.get();
    if (n > 0 && n < next_handle_ && "agent" + std::to_string(n) == h) {
        const std::string m = "agent " + h + " is gone: it went before the last " +
                              std::to_string(kGoneKept) + " agents gone, and asna keeps no more of it";
        Tcl_SetObjResult(interp, Tcl_NewStringObj(m.c_str(), -1));
        Tcl_SetErrorCode(interp, "ASNA", "GONE", h.c_str(), nullptr);
        return nullptr;
    }
    const std::string m = "no agent named \"" + h + "\" (ASNA-agents lists them)";
    Tcl_SetObjResult(interp, Tcl_NewStringObj(m.c_str(), -1));
    Tcl_SetErrorCode(interp, "ASNA", "UNKNOWN", h.c_str(), nullptr);
    return nullptr;
}

bool Manager::made(Tcl_Interp* interp, Tcl_Obj* handle) {
    if (any(interp, handle) != nullptr) return true;
    const std::string h = Tcl_GetString(handle);
    const unsigned n = handle_number(h);
    if (n == 0 || n >= next_handle_ || "agent" + std::to_string(n) != h) return false;
    Tcl_ResetResult(interp);
    return true;
}

Agent* Manager::find(Tcl_Interp* interp, Tcl_Obj* handle) {
    Agent* a = any(interp, handle);
    if (a == nullptr || a->gone.empty()) return a;
    gone_error(interp, *a);
    return nullptr;
}

std::vector<const Agent*> Manager::live() const {
    std::vector<const Agent*> out;
    for (const auto& [n, a] : agents_) {
        if (a->gone.empty()) out.push_back(a.get());
    }
    return out;
}

std::vector<Agent*> Manager::on_link(const Link* link) {
    std::vector<Agent*> out;
    for (auto& [n, a] : agents_) {
        if (a->gone.empty() && a->link.get() == link) out.push_back(a.get());
    }
    return out;
}

bool Manager::let_go(const Link* link, std::uint32_t tag) const {
    for (auto g = gone_.rbegin(); g != gone_.rend(); ++g) {
        auto it = agents_.find(*g);
        if (it != agents_.end() && it->second->link.get() == link && it->second->tag == tag) return it->second->let_go;
    }
    return false;
}

Agent* Manager::by_tag(Link* link, std::uint32_t tag) {
    auto it = tags_.find({link, tag});
    return it == tags_.end() ? nullptr : it->second;
}

void Manager::on_message(Link* link, const appcom::Frame& f) {
    handle_agent_message(*this, by_tag(link, f.destination), *link, f);
}

void Manager::record(Link* link, const appcom::Frame& f, bool sent) {
    const std::uint32_t tag = sent ? f.source : f.destination;
    const Agent* a = tag == 0 ? nullptr : by_tag(link, tag);
    std::string text = f.payload;
    if (f.has(appcom::kReply)) text = (f.has(appcom::kError) ? "error: " : "reply: ") + text;
    history_.add({now_seconds(), sent ? "sent" : "received",
                  a != nullptr ? a->handle : (tag == 0 ? "-" : "tag" + std::to_string(tag)), text});
}

}  // namespace asna
