// "host:port" strings and printable peer addresses.
#pragma once

#include <cstdint>
#include <string>

struct sockaddr;

namespace appcom {

struct Endpoint {
  std::string host;
  std::uint16_t port = 0;
  friend bool operator==(const Endpoint&, const Endpoint&) = default;
};

// Parses "host:port", "[v6-address]:port" (brackets removed from host).
// On failure returns false and sets err to a sentence naming what was wrong.
bool parse_endpoint(const std::string& text, Endpoint& out, std::string& err);

// "127.0.0.1:5123", "[::1]:5123", "localhost:9500".
std::string format_endpoint(const std::string& host, std::uint16_t port);

// Numeric form of an AF_INET/AF_INET6 address; "?" for anything else.
std::string format_peer(const sockaddr* sa);

// The address of a connected socket's peer / a socket's own address.
std::string peer_of(int fd);
std::string local_of(int fd);

}  // namespace appcom
