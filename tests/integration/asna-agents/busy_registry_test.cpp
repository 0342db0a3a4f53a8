// A registry that keeps asna busy: messages queued behind a request's reply do not hold the
// request up, and none of them is lost or reordered.
#include <catch2/catch.hpp>

#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "../scenarios/daemons.hpp"
#include "appcom/endpoint.hpp"
#include "appcom/listener.hpp"
#include "tcl_session.hpp"

namespace {

using namespace std::chrono_literals;

constexpr int kBurst = 40;

// A registry of the test's own, on real sockets: it registers with asnd and answers its
// ASNR-info on that channel; to asna it answers every request "ok", and sends the reply to
// "ASNR-get burst" together with kBurst executions of the last skill registered, in one write,
// the reply first. It ends once the executions are answered (or after a minute without news).
struct BurstRegistry {
    std::atomic<bool> registered{false};
    std::atomic<int> answered{0};
    std::string order;  // "." for each execution answered "ok"

    void run(const appcom::Endpoint& daemon) {
        std::error_code ec;
        std::string why;
        auto listener = appcom::Listener::listen("127.0.0.1", 0, ec, &why);
        auto channel = appcom::Connection::connect(daemon.host, daemon.port, 10s, ec, &why);
        if (!listener || !channel) return;
        const std::string port = std::to_string(listener->port());
        appcom::Frame reg, reply;
        reg.flags = appcom::kString;
        reg.payload = "ASND-register-registry burst 127.0.0.1 " + port + " " + std::to_string(getpid());
        std::unique_ptr<appcom::Connection> agents;
        std::uint32_t skill = 0;
        if (channel->request(reg, reply, 10s) || reply.has(appcom::kError)) return;
        registered = true;
        while (answered < kBurst) {
            pollfd p[2] = {{channel->fd(), POLLIN, 0}, {agents ? agents->fd() : listener->fd(), POLLIN, 0}};
            if (poll(p, 2, 60000) <= 0) return;
            std::vector<appcom::Frame> got;
            if (p[0].revents) {
                if (channel->on_readable(got)) return;
                for (const auto& f : got)
                    if (f.payload == "ASNR-info") channel->send(appcom::make_reply(f, "127.0.0.1 " + port));
                got.clear();
            }
            if (!p[1].revents) continue;
            if (!agents) {
                agents = listener->accept(ec);
                if (!agents) return;
                continue;
            }
            if (agents->on_readable(got)) return;
            for (const auto& f : got) {
                if (f.has(appcom::kReply)) {
                    order += f.payload == "ok" ? "." : "!";
                    ++answered;
                    continue;
                }
                if (f.payload.rfind("ASNR-register-skill", 0) == 0) skill = f.source;
                agents->queue(appcom::make_reply(f, "ok"));
                if (f.payload != "ASNR-get burst") continue;
                for (int i = 0; i < kBurst; ++i) {
                    appcom::Frame ex;
                    ex.flags = appcom::kString | appcom::kReplyExpected;
                    ex.destination = skill;
                    ex.seq = agents->next_seq();
                    ex.payload = "ASNA-execute " + std::to_string(i + 1);
                    agents->queue(ex);
                }
            }
            if (agents->flush(10s)) return;
        }
    }
};

}  // namespace

TEST_CASE("A request returns once its reply is in, not after every message queued behind it") {
    Daemons d;
    EnvVar daemon("ASN_DAEMON", d.address().c_str());
    appcom::Endpoint at;
    std::string why;
    REQUIRE(appcom::parse_endpoint(d.address(), at, why));
    BurstRegistry burst;
    std::thread registry([&] { burst.run(at); });
    for (int i = 0; i < 1000 && !burst.registered; ++i) std::this_thread::sleep_for(10ms);
    REQUIRE(burst.registered);
    TclSession s;
    s.eval("set ::ran {}");
    s.eval("set k [ASNA-become-skill $::asna::daemon_host $::asna::daemon_port burst work {} {{done T}}"
           " -body {main [list lappend ::ran $step]}]");
    s.eval("set u [ASNA-become-unregistered-agent $::asna::daemon_host $::asna::daemon_port burst]");
    CHECK(s.eval("ASNA-send $u {ASNR-get burst}") == "ok");
    // At most the first of the executions that came behind the reply ran inside the request.
    CHECK(std::stoi(s.eval("llength $::ran")) <= 1);
    s.wait_for("[llength $::ran] == " + std::to_string(kBurst));
    registry.join();
    std::string expected;
    for (int i = 1; i <= kBurst; ++i) expected += (i > 1 ? " " : "") + std::to_string(i);
    CHECK(s.eval("set ::ran") == expected);  // every one, in order
    CHECK(burst.answered == kBurst);
    CHECK(burst.order == std::string(kBurst, '.'));
}
