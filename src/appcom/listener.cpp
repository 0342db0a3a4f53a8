// The listening side: bind, listen, accept without blocking.
#include "appcom/listener.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "appcom/endpoint.hpp"
#include "appcom/errors.hpp"
#include "socket.hpp"

namespace appcom {

std::unique_ptr<Listener> Listener::listen(const std::string& host, std::uint16_t port,
                                           std::error_code& ec, std::string* why) {
  std::string detail;
  int fd = net::listen_tcp(host, port, ec, detail);
  if (fd < 0) {
    if (why) *why = describe_error(ec, format_endpoint(host, port), detail);
    return nullptr;
  }
  sockaddr_storage ss{};
  socklen_t len = sizeof ss;
  getsockname(fd, reinterpret_cast<sockaddr*>(&ss), &len);
  std::uint16_t bound = port;
  std::string local = format_peer(reinterpret_cast<sockaddr*>(&ss));
  auto colon = local.rfind(':');
  if (colon != std::string::npos) bound = static_cast<std::uint16_t>(std::stoul(local.substr(colon + 1)));
  return std::unique_ptr<Listener>(new Listener(fd, host, bound));
}

Listener::Listener(int fd, std::string host, std::uint16_t port)
    : fd_(fd), host_(std::move(host)), port_(port) {}

Listener::~Listener() {
  if (fd_ >= 0) ::close(fd_);
}

std::string Listener::address() const { return local_of(fd_); }

std::unique_ptr<Connection> Listener::accept(std::error_code& ec) {
  ec.clear();
  for (;;) {
    // The peer's address as accept() gives it: a peer that resets before it is accepted can
    // no longer be asked (getpeername fails), and every line about it would name it "?".
    sockaddr_storage ss{};
    socklen_t len = sizeof ss;
    int fd = ::accept4(fd_, reinterpret_cast<sockaddr*>(&ss), &len, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd >= 0) return std::make_unique<Connection>(fd, format_peer(reinterpret_cast<sockaddr*>(&ss)));
    if (errno == EINTR) continue;
    // A client that gave up before we got to it is not our failure.
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ECONNABORTED) return nullptr;
    ec = errc::accept_failed;
    return nullptr;
  }
}

}  // namespace appcom
