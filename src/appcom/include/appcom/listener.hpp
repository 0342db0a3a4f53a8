// A listening TCP socket. Non-blocking: accept() returns nullptr with no
// error when nobody is waiting, so it can sit in any event loop.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <system_error>

#include "appcom/connection.hpp"

namespace appcom {

class Listener {
 public:
  // host "" or "*" listens on every IPv4 address; "::" on every IPv6 (and,
  // as the system allows, IPv4) address. Port 0 picks a free port: port()
  // reports it. Errors: unknown_host, no_stream_socket, bind_failed,
  // listen_failed; why (if given) receives the full message.
  static std::unique_ptr<Listener> listen(const std::string& host, std::uint16_t port,
                                          std::error_code& ec, std::string* why = nullptr);
  ~Listener();
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;

  int fd() const { return fd_; }
  std::uint16_t port() const { return port_; }
  std::string address() const;  // "127.0.0.1:5123", "[::1]:5123"

  // nullptr and no error when nothing is pending; accept_failed otherwise.
  std::unique_ptr<Connection> accept(std::error_code& ec);

 private:
  Listener(int fd, std::string host, std::uint16_t port);
  int fd_;
  std::string host_;
  std::uint16_t port_;
};

}  // namespace appcom
