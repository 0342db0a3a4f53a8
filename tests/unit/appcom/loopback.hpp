// A real TCP connection over loopback with both ends in this process.
#pragma once

#include <poll.h>

#include <catch2/catch.hpp>
#include <memory>

#include "appcom/connection.hpp"
#include "appcom/listener.hpp"

struct Loopback {
  std::unique_ptr<appcom::Listener> listener;
  std::unique_ptr<appcom::Connection> client;  // the connecting side
  std::unique_ptr<appcom::Connection> server;  // the accepted side
};

inline Loopback make_loopback(const std::string& host = "127.0.0.1") {
  Loopback lb;
  std::error_code ec;
  std::string why;
  lb.listener = appcom::Listener::listen(host, 0, ec, &why);
  INFO(why);
  REQUIRE(lb.listener);
  REQUIRE(lb.listener->port() != 0);
  lb.client = appcom::Connection::connect(host, lb.listener->port(), std::chrono::seconds(5), ec, &why);
  INFO(why);
  REQUIRE(lb.client);
  pollfd p{lb.listener->fd(), POLLIN, 0};
  REQUIRE(poll(&p, 1, 5000) == 1);
  lb.server = lb.listener->accept(ec);
  REQUIRE(!ec);
  REQUIRE(lb.server);
  return lb;
}

// Reads from c until it reports an error; returns the error, frames in out.
inline std::error_code read_until_error(appcom::Connection& c, std::vector<appcom::Frame>& out) {
  for (;;) {
    pollfd p{c.fd(), POLLIN, 0};
    REQUIRE(poll(&p, 1, 10000) == 1);
    if (auto ec = c.on_readable(out)) return ec;
  }
}
