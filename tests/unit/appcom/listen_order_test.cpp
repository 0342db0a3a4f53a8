// The order a listener tries the addresses a name resolved to.
#include <netdb.h>
#include <sys/socket.h>

#include <catch2/catch.hpp>
#include <vector>

#include "socket.hpp"

TEST_CASE("a name on ::1 and 127.0.0.1 is listened on at 127.0.0.1 first, each kind in resolver order") {
  // As getaddrinfo gives localhost where the hosts file has both: ::1 first.
  std::vector<addrinfo> r(4);
  const int families[] = {AF_INET6, AF_INET, AF_INET6, AF_INET};
  for (std::size_t i = 0; i < r.size(); ++i) {
    r[i].ai_family = families[i];
    r[i].ai_next = i + 1 < r.size() ? &r[i + 1] : nullptr;
  }
  const auto order = appcom::net::listen_order(&r[0]);
  CHECK(order == std::vector<const addrinfo*>{&r[1], &r[3], &r[0], &r[2]});
  CHECK(appcom::net::listen_order(nullptr).empty());
  // IPv6 alone stays as it was.
  r[0].ai_next = nullptr;
  CHECK(appcom::net::listen_order(&r[0]) == std::vector<const addrinfo*>{&r[0]});
}
