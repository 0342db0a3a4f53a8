// Parsing "host:port" and printing socket addresses.
#include "appcom/endpoint.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cctype>

namespace appcom {

bool parse_endpoint(const std::string& text, Endpoint& out, std::string& err) {
  std::string host, port;
  if (!text.empty() && text[0] == '[') {
    auto close = text.find(']');
    if (close == std::string::npos) {
      err = "address '" + text + "' opens '[' without a closing ']'";
      return false;
    }
    host = text.substr(1, close - 1);
    if (close + 1 >= text.size() || text[close + 1] != ':') {
      err = "address '" + text + "' needs ':PORT' after ']'";
      return false;
    }
    port = text.substr(close + 2);
  } else {
    auto colon = text.rfind(':');
    if (colon == std::string::npos) {
      err = "address '" + text + "' has no ':PORT' (expected HOST:PORT)";
      return false;
    }
    host = text.substr(0, colon);
    if (host.find(':') != std::string::npos) {
      err = "address '" + text + "' has an IPv6 host without brackets (write [HOST]:PORT)";
      return false;
    }
    port = text.substr(colon + 1);
  }
  if (host.empty()) {
    err = "address '" + text + "' has an empty host";
    return false;
  }
  // As the port is: " 127.0.0.1:9500" used to pass, and fail later as an unknown host " 127.0.0.1".
  for (char c : host) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      err = "address '" + text + "' has a blank in its host";
      return false;
    }
  }
  if (port.empty() || port.size() > 5) {
    err = "address '" + text + "' has port '" + port + "', expected a number from 0 to 65535";
    return false;
  }
  unsigned long n = 0;
  for (char c : port) {
    if (!std::isdigit(static_cast<unsigned char>(c))) {
      err = "address '" + text + "' has port '" + port + "', expected a number from 0 to 65535";
      return false;
    }
    n = n * 10 + static_cast<unsigned long>(c - '0');
  }
  if (n > 65535) {
    err = "address '" + text + "' has port " + port + ", above 65535";
    return false;
  }
  out.host = host;
  out.port = static_cast<std::uint16_t>(n);
  return true;
}

std::string format_endpoint(const std::string& host, std::uint16_t port) {
  if (host.find(':') != std::string::npos) return "[" + host + "]:" + std::to_string(port);
  return host + ":" + std::to_string(port);
}

std::string format_peer(const sockaddr* sa) {
  char b[INET6_ADDRSTRLEN] = "?";
  if (sa->sa_family == AF_INET) {
    auto* in = reinterpret_cast<const sockaddr_in*>(sa);
    inet_ntop(AF_INET, &in->sin_addr, b, sizeof b);
    return format_endpoint(b, ntohs(in->sin_port));
  }
  if (sa->sa_family == AF_INET6) {
    auto* in6 = reinterpret_cast<const sockaddr_in6*>(sa);
    inet_ntop(AF_INET6, &in6->sin6_addr, b, sizeof b);
    return format_endpoint(b, ntohs(in6->sin6_port));
  }
  return "?";
}

std::string peer_of(int fd) {
  sockaddr_storage ss{};
  socklen_t len = sizeof ss;
  if (getpeername(fd, reinterpret_cast<sockaddr*>(&ss), &len) != 0) return "?";
  return format_peer(reinterpret_cast<sockaddr*>(&ss));
}

std::string local_of(int fd) {
  sockaddr_storage ss{};
  socklen_t len = sizeof ss;
  if (getsockname(fd, reinterpret_cast<sockaddr*>(&ss), &len) != 0) return "?";
  return format_peer(reinterpret_cast<sockaddr*>(&ss));
}

}  // namespace appcom
