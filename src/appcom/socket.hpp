// Plain socket calls, in the manner of Redis' anet.c. Internal to appcom.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <system_error>
#include <vector>

struct addrinfo;

namespace appcom::net {

// Non-blocking, close-on-exec; TCP_NODELAY where it applies. false + errno on failure.
bool make_nonblocking(int fd);
void set_nodelay(int fd);

// Connected non-blocking socket, or -1 with ec and detail set. peer receives
// the numeric address reached (or host:port when nothing was reached).
int connect_tcp(const std::string& host, std::uint16_t port, std::chrono::milliseconds timeout,
                std::error_code& ec, std::string& detail, std::string& peer);

// The addresses a name resolved to, in the order a listener tries them: the
// IPv4 ones first (localhost on 127.0.0.1 and ::1 listens where scripts
// naming 127.0.0.1 find it), then the others, each kind in resolver order.
std::vector<const addrinfo*> listen_order(const addrinfo* resolved);

// Bound, listening, non-blocking socket, or -1 with ec and detail set.
int listen_tcp(const std::string& host, std::uint16_t port, std::error_code& ec, std::string& detail);

// Milliseconds left until deadline, clamped to [0, INT_MAX] for poll().
int ms_until(std::chrono::steady_clock::time_point deadline);

}  // namespace appcom::net
