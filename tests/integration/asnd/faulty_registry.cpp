// A registry that goes wrong in the ways the real asnr does not, so the asnd
// tests reach asnd's paths for them: a real process that asnd spawns with
// the registry's command line, which listens, calls asnd back with
// ASND-register-registry, answers ASNR-info and ASNR-shutdown on the channel,
// and registers again whenever the channel breaks. Every working path of
// asnd is tested with the real asnr; this program only adds the faults.
//
// Its name picks its fault, so one asnd can exercise every path:
//   fail-*   exits with status 1 before calling back
//   hang-*   never calls back
//   mute-*   calls back, then never answers ASNR-info
//   stuck-*  calls back, then never answers ASNR-info, ignores SIGTERM and,
//            once its channel breaks, does nothing more (a stuck process)
//   wild-*   reports 0.0.0.0 as its host (which the real asnr, listening on
//            every address, never does: it reports its channel's address)
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "appcom/appcom.hpp"

namespace {

using namespace std::chrono_literals;

bool starts(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

struct FaultyRegistry {
  std::string name;
  appcom::Endpoint daemon;
  std::unique_ptr<appcom::Listener> listener;
  std::unique_ptr<appcom::Connection> channel;
  std::chrono::steady_clock::time_point lost = std::chrono::steady_clock::now();

  // Connects and registers; false if asnd is not there (yet).
  bool call_back() {
    std::error_code ec;
    auto c = appcom::Connection::connect(daemon.host, daemon.port, 2s, ec);
    if (!c) return false;
    appcom::Frame req, reply;
    req.flags = appcom::kString;
    std::string host = starts(name, "wild-") ? "0.0.0.0" : "127.0.0.1";
    req.payload = "ASND-register-registry " + name + " " + host + " " + std::to_string(listener->port()) + " " +
                  std::to_string(getpid());
    if (c->request(req, reply, 5s)) return false;
    if (reply.has(appcom::kError)) {
      std::fprintf(stderr, "faulty-registry %s: refused: %s\n", name.c_str(), reply.payload.c_str());
      std::exit(3);
    }
    channel = std::move(c);
    // asnd may ask ASNR-info the moment it has the registration, so that
    // question can arrive with the reply and wait in pending(): answer it.
    while (!channel->pending().empty()) {
      appcom::Frame f = std::move(channel->pending().front());
      channel->pending().pop_front();
      on_channel_frame(f);
    }
    return true;
  }

  void on_channel_frame(const appcom::Frame& f) {
    if (f.has(appcom::kReply)) return;
    if (f.payload == "ASNR-info") {
      if (starts(name, "mute-") || starts(name, "stuck-")) return;
      std::string host = starts(name, "wild-") ? "0.0.0.0" : "127.0.0.1";
      channel->send(appcom::make_reply(f, host + " " + std::to_string(listener->port())));
    } else if (f.payload == "ASNR-shutdown") {
      channel->send(appcom::make_reply(f, "ok"));
      channel->flush(2s);
      std::exit(0);
    } else if (f.has(appcom::kReplyExpected)) {
      channel->send(appcom::make_reply(f, "faulty-registry: unknown command", true));
    }
  }

  void run() {
    for (;;) {
      if (!channel || channel->closed()) {
        if (channel && starts(name, "stuck-")) {
          for (;;) pause();
        }
        channel.reset();
        // A registry whose daemon never comes back does not linger forever.
        if (std::chrono::steady_clock::now() - lost > 60s) std::exit(4);
        if (!call_back()) {
          std::this_thread::sleep_for(100ms);
          continue;
        }
      }
      appcom::EventLoop loop;
      loop.watch(channel->fd(), appcom::EventLoop::kReadable, [&](int, int) {
        std::vector<appcom::Frame> frames;
        auto ec = channel->on_readable(frames);
        for (auto& f : frames) on_channel_frame(f);
        if (ec) loop.stop();
      });
      loop.run();
      if (channel && channel->closed()) lost = std::chrono::steady_clock::now();
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  FaultyRegistry s;
  std::string daemon, listen = "127.0.0.1:0";
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string a = argv[i];
    if (a == "--name") s.name = argv[i + 1];
    else if (a == "--daemon") daemon = argv[i + 1];
    else if (a == "--listen") listen = argv[i + 1];
  }
  std::string err;
  appcom::Endpoint at;
  if (s.name.empty() || !appcom::parse_endpoint(daemon, s.daemon, err) || !appcom::parse_endpoint(listen, at, err)) {
    std::fprintf(stderr, "usage: asnd-faulty-registry --name NAME --daemon HOST:PORT --listen HOST:PORT\n");
    return 2;
  }
  if (starts(s.name, "fail-")) {
    std::fprintf(stderr, "faulty-registry %s: failing on purpose\n", s.name.c_str());
    return 1;
  }
  if (starts(s.name, "stuck-")) signal(SIGTERM, SIG_IGN);
  if (starts(s.name, "hang-")) {
    for (;;) pause();
  }
  std::error_code ec;
  s.listener = appcom::Listener::listen(at.host, at.port, ec, &err);
  if (!s.listener) {
    std::fprintf(stderr, "faulty-registry %s: %s\n", s.name.c_str(), err.c_str());
    return 1;
  }
  s.run();
}
