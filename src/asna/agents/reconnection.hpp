#pragma once
// Reaching a registry again after its connection broke: ask the daemon for it by name (asnd
// respawns a registry that died), connect, and hand the new connection over; the manager then
// registers the agents again. Tried at once, then every half second until the deadline.
// Nothing here waits inside the event loop: each step runs from a timer or a reply, so the
// console and the agents of other registries are served meanwhile.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <tcl.h>

#include "link.hpp"

namespace asna {

inline constexpr std::chrono::milliseconds kRetryInterval{500};

class Reconnection : public std::enable_shared_from_this<Reconnection> {
public:
    using Found = std::function<void(std::shared_ptr<Link> registry)>;
    using Failed = std::function<void(const std::string& last_failure)>;

    // found or failed is called once, from the event loop; the owner may then drop this.
    Reconnection(std::string daemon_host, std::uint16_t daemon_port, std::string registry,
                 std::chrono::steady_clock::time_point deadline, Found found, Failed failed);
    ~Reconnection();
    Reconnection(const Reconnection&) = delete;
    Reconnection& operator=(const Reconnection&) = delete;

    // Schedules the first attempt.
    void start();

private:
    static void on_retry(ClientData data);
    static void on_no_answer(ClientData data);
    void attempt();
    void located(const appcom::Frame* reply, const std::string& why);
    void retry(const std::string& why);
    void stop_asking(const std::string& why);

    std::string daemon_host_;
    std::uint16_t daemon_port_;
    std::string registry_;
    std::chrono::steady_clock::time_point deadline_;
    Found found_;
    Failed failed_;
    std::shared_ptr<Link> daemon_;  // while asking the daemon
    Tcl_TimerToken retry_timer_ = nullptr;
    Tcl_TimerToken answer_timer_ = nullptr;
    bool done_ = false;
};

}  // namespace asna
