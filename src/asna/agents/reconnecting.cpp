// The manager's half of reconnecting (reconnection.hpp finds the registry again): what a lost
// connection does to its agents, registering them again on the new connection, and retiring
// them when no registry came back in time.
#include <cstdio>

#include "appcom/endpoint.hpp"
#include "manager.hpp"
#include "registration.hpp"
#include "note.hpp"

namespace asna {
namespace {

// How long the new registry has to answer the registrations.
constexpr std::chrono::seconds kReplayTimeout{15};

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

// The registrations sent to one new connection; the last answer says how it went.
struct Manager::Replay {
    std::string registry;
    std::string where;
    std::chrono::steady_clock::time_point lost_at;
    std::map<const Agent*, int> unanswered;
    AgentsInUse in_use;  // the answers' handlers hold their agents
    int registered = 0;
    int refused = 0;
    bool broken = false;  // the new connection broke too
};

double Manager::reconnect_seconds() {
    Tcl_Obj* v = Tcl_GetVar2Ex(interp_, "::asna::reconnect_seconds", nullptr, TCL_GLOBAL_ONLY);
    double s = kDefaultReconnectSeconds;
    if (v != nullptr && (Tcl_GetDoubleFromObj(nullptr, v, &s) != TCL_OK || !(s >= 0 && s <= 86400))) {
        note("asna: ::asna::reconnect_seconds is \"%s\", not a number of seconds from 0 to 86400: using %g\n",
             Tcl_GetString(v), kDefaultReconnectSeconds);
        s = kDefaultReconnectSeconds;
    }
    return s;
}

// Other agents, on other registries, carry on.
void Manager::on_close(Link* link, const std::string& key, const std::string& why) {
    std::vector<Agent*> lost = on_link(link);
    for (auto it = tags_.begin(); it != tags_.end();) {
        it = it->first.first == link ? tags_.erase(it) : std::next(it);
    }
    auto it = registries_.find(key);
    if (lost.empty() || it == registries_.end()) return;
    Registry& r = it->second;
    r.lost = "connection to registry " + r.name + " lost: " + why;
    const double limit = reconnect_seconds();
    if (limit <= 0) {
        for (Agent* a : lost) {
            retire(*a, r.lost);
            a->gone_with_connection = true;
        }
        note("asna: %s (%zu agents gone)\n", r.lost.c_str(), lost.size());
        return;
    }
    using namespace std::chrono;
    r.lost_at = steady_clock::now();
    const auto deadline = r.lost_at + duration_cast<steady_clock::duration>(duration<double>(limit));
    r.back_by = deadline + kReplayTimeout;
    for (Agent* a : lost) {
        a->reconnecting = true;
        a->back_by = r.back_by;
        // The new registry will not be waiting for this skill to complete.
        if (a->executing) ++a->completions_lost;
        a->executing = false;
    }
    note("asna: %s; reconnecting through the daemon at %s for up to %g s (%zu agents)\n",
         r.lost.c_str(), appcom::format_endpoint(r.daemon_host, r.daemon_port).c_str(), limit,
         lost.size());
    r.reconnection = std::make_shared<Reconnection>(
        r.daemon_host, r.daemon_port, r.name, deadline,
        [this, key](std::shared_ptr<Link> l) { resume(key, std::move(l)); },
        [this, key](const std::string& w) { give_up(key, w); });
    r.reconnection->start();
}

// Every agent moves to the new connection, keeping its handle and tag, before any is sent:
// if this connection breaks too, on_close finds them all on it.
void Manager::resume(const std::string& key, std::shared_ptr<Link> link) {
    Registry& r = registries_.at(key);
    r.reconnection.reset();
    const std::vector<Agent*> agents = on_link(r.link.get());
    r.link = link;
    attach(link, key);
    auto replay = std::make_shared<Replay>();
    replay->registry = r.name;
    replay->where = link->peer();
    replay->lost_at = r.lost_at;
    for (Agent* a : agents) {
        a->link = link;
        tags_[{link.get(), a->tag}] = a;
    }
    if (agents.empty()) {
        link->close("its agents were killed while asna reconnected");
        return;
    }
    // The agents first, each with what it asked for since; then the settings, once every
    // agent they may name is registered again.
    struct Send {
        Agent* by;
        std::string command;
        bool registration;
        std::string what;  // for a refusal
    };
    std::vector<Send> plan;
    for (Agent* a : agents) {
        plan.push_back({a, registration_command(*a), true, a->describe()});
        for (std::string& c : follow_up_commands(*a)) plan.push_back({a, std::move(c), false, a->describe()});
    }
    for (const Registry::Setting& s : r.settings) {
        Agent* by = nullptr;
        for (Agent* a : agents) {
            if (s.from != nullptr && a == s.from) by = a;
            if (by == nullptr && a->role == Role::unregistered) by = a;
        }
        if (by == nullptr) {
            note("asna: \"%s\" not sent again to registry %s: no control agent of this asna is left on it\n",
                 s.command.c_str(), r.name.c_str());
            continue;
        }
        plan.push_back({by, s.command, false, "\"" + s.command + "\" (set through " + by->handle + ")"});
    }
    for (const Send& p : plan) ++replay->unanswered[p.by];
    for (Send& p : plan) {
        appcom::Frame f;
        f.source = p.by->tag;
        f.payload = p.command;
        std::string why;
        auto done = [this, a = p.by, replay, registration = p.registration,
                     what = std::move(p.what)](const appcom::Frame* reply, const std::string&) {
            replayed(*a, replay, registration, what, reply);
        };
        if (!link->request_async(f, done, why)) return;  // on_close has taken over
    }
}

void Manager::replayed(Agent& a, const std::shared_ptr<Replay>& replay, bool registration,
                       const std::string& what, const appcom::Frame* reply) {
    if (reply == nullptr) {
        replay->broken = true;  // on_close is reconnecting again
        return;
    }
    if (reply->has(appcom::kError) && a.gone.empty()) {
        note("asna: registry %s refused %s when it was sent again: %s\n",
             replay->registry.c_str(), what.c_str(), reply->payload.c_str());
        if (registration) {
            retire(a, "registry " + replay->registry + " refused to register it again: " + reply->payload);
            ++replay->refused;
        }
    }
    if (--replay->unanswered[&a] > 0) return;
    replay->unanswered.erase(&a);
    if (a.gone.empty()) {
        a.reconnecting = false;
        ++replay->registered;
    }
    if (!replay->unanswered.empty() || replay->broken) return;
    note("asna: registry %s back at %s after %.2f s, %d agents registered again%s\n",
         replay->registry.c_str(), replay->where.c_str(), seconds_since(replay->lost_at),
         replay->registered,
         replay->refused > 0 ? (", " + std::to_string(replay->refused) + " refused").c_str() : "");
}

void Manager::give_up(const std::string& key, const std::string& why) {
    Registry& r = registries_.at(key);
    r.reconnection.reset();
    const std::vector<Agent*> agents = on_link(r.link.get());
    const std::string gone = r.lost + "; no registry came back within " +
                             std::to_string(static_cast<int>(seconds_since(r.lost_at) + 0.5)) +
                             " s (last attempt: " + why + ")";
    for (Agent* a : agents) {
        retire(*a, gone);
        a->gone_with_connection = true;
    }
    note("asna: %s (%zu agents gone)\n", gone.c_str(), agents.size());
}

}  // namespace asna
