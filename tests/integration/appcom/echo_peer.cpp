// appcom-echo-peer HOST:PORT -- connects and sends every frame back: as a
// reply when one is expected, unchanged otherwise. Exits 0 when the other
// side closes, 1 on any other error. Driven by appcom's own EventLoop.
#include <cstdio>

#include "appcom/connection.hpp"
#include "appcom/endpoint.hpp"
#include "appcom/errors.hpp"
#include "appcom/event_loop.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: appcom-echo-peer HOST:PORT\n");
    return 2;
  }
  appcom::Endpoint ep;
  std::string err;
  if (!appcom::parse_endpoint(argv[1], ep, err)) {
    std::fprintf(stderr, "appcom-echo-peer: %s\n", err.c_str());
    return 2;
  }
  std::error_code ec;
  std::string why;
  auto c = appcom::Connection::connect(ep.host, ep.port, std::chrono::seconds(10), ec, &why);
  if (!c) {
    std::fprintf(stderr, "appcom-echo-peer: %s\n", why.c_str());
    return 1;
  }
  appcom::EventLoop loop;
  int status = 0;
  std::vector<appcom::Frame> in;
  auto update_mask = [&] {
    loop.set_mask(c->fd(), appcom::EventLoop::kReadable | (c->wants_write() ? appcom::EventLoop::kWritable : 0));
  };
  auto done = [&](std::error_code e) {
    if (e != appcom::errc::connection_closed) {
      std::fprintf(stderr, "appcom-echo-peer: %s\n", c->describe(e).c_str());
      status = 1;
    }
    loop.unwatch(c->fd());
    loop.stop();
  };
  loop.watch(c->fd(), appcom::EventLoop::kReadable, [&](int fd, int mask) {
    if (mask & appcom::EventLoop::kWritable) {
      if (auto e = c->on_writable()) return done(e);
    }
    if (mask & appcom::EventLoop::kReadable) {
      in.clear();
      auto e = c->on_readable(in);
      for (auto& f : in) {
        if (c->closed()) break;
        auto out = f.has(appcom::kReplyExpected) ? appcom::make_reply(f, f.payload) : f;
        if (auto se = c->send(out)) return done(se);
      }
      if (e) return done(e);
    }
    if (loop.watching(fd)) update_mask();
  });
  loop.run();
  return status;
}
