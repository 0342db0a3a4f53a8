#include "reconnection.hpp"

#include <algorithm>

#include "appcom/endpoint.hpp"
#include "client_secret.hpp"
#include "daemon_client.hpp"

namespace asna {
namespace {

// A registry that asnd just relayed is up: connecting to it takes no time.
constexpr std::chrono::milliseconds kRegistryConnectTimeout{1000};

int millis(std::chrono::steady_clock::duration d) {
    return static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(d).count());
}

}  // namespace

Reconnection::Reconnection(std::string daemon_host, std::uint16_t daemon_port, std::string registry,
                           std::chrono::steady_clock::time_point deadline, Found found, Failed failed)
    : daemon_host_(std::move(daemon_host)),
      daemon_port_(daemon_port),
      registry_(std::move(registry)),
      deadline_(deadline),
      found_(std::move(found)),
      failed_(std::move(failed)) {}

Reconnection::~Reconnection() {
    if (retry_timer_ != nullptr) Tcl_DeleteTimerHandler(retry_timer_);
    if (answer_timer_ != nullptr) Tcl_DeleteTimerHandler(answer_timer_);
    if (daemon_) {
        daemon_->detach();
        daemon_->close("asna stopped reconnecting");
    }
}

void Reconnection::start() { retry_timer_ = Tcl_CreateTimerHandler(0, on_retry, this); }

void Reconnection::on_retry(ClientData data) {
    auto self = static_cast<Reconnection*>(data)->shared_from_this();
    self->retry_timer_ = nullptr;
    self->attempt();
}

void Reconnection::on_no_answer(ClientData data) {
    auto self = static_cast<Reconnection*>(data)->shared_from_this();
    self->answer_timer_ = nullptr;
    // Closing the link runs the request's handler, which retries.
    if (self->daemon_) self->daemon_->close("no answer in time");
}

void Reconnection::attempt() {
    if (done_) return;
    std::string why;
    daemon_ = open_daemon(daemon_host_, daemon_port_, why);
    if (!daemon_) return retry(why);
    std::weak_ptr<Reconnection> weak = weak_from_this();
    auto on_reply = [weak](const appcom::Frame* reply, const std::string& w) {
        if (auto self = weak.lock()) self->located(reply, w);
    };
    if (!daemon_->request_async(registry_info_request(registry_), on_reply, why)) {
        stop_asking("");
        return retry("cannot ask the daemon at " + appcom::format_endpoint(daemon_host_, daemon_port_) +
                     ": " + why);
    }
    // asnd may be spawning the registry; give it what time is left, within reason.
    const auto left = std::clamp(deadline_ - std::chrono::steady_clock::now(),
                                 std::chrono::steady_clock::duration(std::chrono::seconds(1)),
                                 std::chrono::steady_clock::duration(kLocateTimeout));
    answer_timer_ = Tcl_CreateTimerHandler(millis(left), on_no_answer, this);
}

void Reconnection::stop_asking(const std::string& why) {
    if (answer_timer_ != nullptr) Tcl_DeleteTimerHandler(answer_timer_);
    answer_timer_ = nullptr;
    auto d = std::move(daemon_);
    if (d) d->close(why.empty() ? "done" : why);
}

void Reconnection::located(const appcom::Frame* reply, const std::string& why) {
    auto keep = shared_from_this();  // found_ and failed_ may drop the owner's reference
    stop_asking("");
    const std::string where = appcom::format_endpoint(daemon_host_, daemon_port_);
    if (reply == nullptr) {
        return retry("the daemon at " + where + " did not locate registry " + registry_ + ": " + why);
    }
    std::string host;
    std::uint16_t port = 0;
    std::string w;
    if (!parse_registry_address(where, registry_, *reply, host, port, w)) return retry(w);
    auto link = Link::open(host, port, client_secret(), kRegistryConnectTimeout, w);
    if (!link) {
        return retry("cannot reach registry " + registry_ + " at " + appcom::format_endpoint(host, port) +
                     ": " + w);
    }
    done_ = true;
    found_(std::move(link));
}

void Reconnection::retry(const std::string& why) {
    auto keep = shared_from_this();
    if (std::chrono::steady_clock::now() + kRetryInterval > deadline_) {
        done_ = true;
        failed_(why);
        return;
    }
    retry_timer_ = Tcl_CreateTimerHandler(static_cast<int>(kRetryInterval.count()), on_retry, this);
}

}  // namespace asna
