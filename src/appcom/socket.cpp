// Resolving, connecting and listening over getaddrinfo, IPv4 and IPv6 alike.
#include "socket.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <vector>

#include "appcom/endpoint.hpp"
#include "appcom/errors.hpp"

namespace appcom::net {

bool make_nonblocking(int fd) {
  int fl = fcntl(fd, F_GETFL);
  if (fl < 0 || fcntl(fd, F_SETFL, fl | O_NONBLOCK) < 0) return false;
  return fcntl(fd, F_SETFD, FD_CLOEXEC) == 0;
}

void set_nodelay(int fd) {
  int one = 1;
  // Fails harmlessly on non-TCP sockets (socketpairs in tests).
  (void)setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
}

int ms_until(std::chrono::steady_clock::time_point deadline) {
  auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
  if (left.count() <= 0) return 0;
  return left.count() > INT_MAX ? INT_MAX : static_cast<int>(left.count());
}

namespace {

addrinfo* resolve(const std::string& host, std::uint16_t port, bool passive, std::error_code& ec,
                  std::string& detail) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICSERV | (passive ? AI_PASSIVE : 0);
  addrinfo* res = nullptr;
  std::string service = std::to_string(port);
  const char* node = host.empty() || host == "*" ? nullptr : host.c_str();
  if (node == nullptr) hints.ai_family = AF_INET;
  int rc = getaddrinfo(node, service.c_str(), &hints, &res);
  if (rc != 0) {
    ec = errc::unknown_host;
    detail = rc == EAI_SYSTEM ? std::strerror(errno) : gai_strerror(rc);
    return nullptr;
  }
  return res;
}

// Waits for a non-blocking connect to finish; 0 on success, else an errno.
int finish_connect(int fd, std::chrono::steady_clock::time_point deadline) {
  for (;;) {
    pollfd p{fd, POLLOUT, 0};
    int n = poll(&p, 1, ms_until(deadline));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return ETIMEDOUT;
    int err = 0;
    socklen_t len = sizeof err;
    if (getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) != 0) return errno;
    return err;
  }
}

}  // namespace

int connect_tcp(const std::string& host, std::uint16_t port, std::chrono::milliseconds timeout,
                std::error_code& ec, std::string& detail, std::string& peer) {
  peer = format_endpoint(host, port);
  addrinfo* res = resolve(host, port, false, ec, detail);
  if (res == nullptr) return -1;
  auto deadline = std::chrono::steady_clock::now() + timeout;
  int fd = -1;
  for (addrinfo* ai = res; ai != nullptr; ai = ai->ai_next) {
    fd = socket(ai->ai_family, ai->ai_socktype, ai->ai_protocol);
    if (fd < 0) {
      ec = errc::no_stream_socket;
      detail = std::strerror(errno);
      continue;
    }
    peer = format_peer(ai->ai_addr);
    int err = make_nonblocking(fd) ? 0 : errno;
    if (err == 0 && connect(fd, ai->ai_addr, ai->ai_addrlen) != 0) {
      err = errno == EINPROGRESS || errno == EINTR ? finish_connect(fd, deadline) : errno;
    }
    if (err == 0) {
      set_nodelay(fd);
      ec.clear();
      detail.clear();
      break;
    }
    ec = err == ETIMEDOUT ? make_error_code(errc::connect_timeout) : make_error_code(errc::connect_failed);
    detail = err == ETIMEDOUT ? "no answer within " + std::to_string(timeout.count()) + " ms"
                              : std::strerror(err);
    ::close(fd);
    fd = -1;
    if (err == ETIMEDOUT) break;  // the budget is spent
  }
  freeaddrinfo(res);
  return fd;
}

std::vector<const addrinfo*> listen_order(const addrinfo* resolved) {
  std::vector<const addrinfo*> order;
  for (const addrinfo* ai = resolved; ai != nullptr; ai = ai->ai_next)
    if (ai->ai_family == AF_INET) order.push_back(ai);
  for (const addrinfo* ai = resolved; ai != nullptr; ai = ai->ai_next)
    if (ai->ai_family != AF_INET) order.push_back(ai);
  return order;
}

int listen_tcp(const std::string& host, std::uint16_t port, std::error_code& ec, std::string& detail) {
  addrinfo* res = resolve(host, port, true, ec, detail);
  if (res == nullptr) return -1;
  // A client given the name tries every address; the listener takes the first that binds.
  int fd = -1;
  for (const addrinfo* ai : listen_order(res)) {
    fd = socket(ai->ai_family, ai->ai_socktype, ai->ai_protocol);
    if (fd < 0) {
      ec = errc::no_stream_socket;
      detail = std::strerror(errno);
      continue;
    }
    int one = 1;
    // A restarted daemon must not wait out TIME_WAIT to get its port back.
    (void)setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (bind(fd, ai->ai_addr, ai->ai_addrlen) != 0) {
      const int err = errno;
      ec = errc::bind_failed;
      detail = std::strerror(err);
      // The port is taken at this name: say so, rather than listen beside its owner.
      if (err == EADDRINUSE) {
        ::close(fd);
        fd = -1;
        break;
      }
    } else if (listen(fd, 128) != 0) {
      ec = errc::listen_failed;
      detail = std::strerror(errno);
    } else if (!make_nonblocking(fd)) {
      ec = errc::listen_failed;
      detail = std::strerror(errno);
    } else {
      ec.clear();
      detail.clear();
      break;
    }
    ::close(fd);
    fd = -1;
  }
  freeaddrinfo(res);
  return fd;
}

}  // namespace appcom::net
