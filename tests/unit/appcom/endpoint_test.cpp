#include <netinet/in.h>
#include <arpa/inet.h>

#include <catch2/catch.hpp>

#include "appcom/endpoint.hpp"

using appcom::Endpoint;

namespace {

Endpoint parse_ok(const std::string& s) {
  Endpoint e;
  std::string err;
  INFO(s);
  REQUIRE(appcom::parse_endpoint(s, e, err));
  REQUIRE(err.empty());
  return e;
}

std::string parse_err(const std::string& s) {
  Endpoint e{"unchanged", 7};
  std::string err;
  INFO(s);
  REQUIRE_FALSE(appcom::parse_endpoint(s, e, err));
  REQUIRE(e == Endpoint{"unchanged", 7});
  return err;
}

}  // namespace

TEST_CASE("endpoint: host:port forms that parse") {
  REQUIRE(parse_ok("127.0.0.1:9500") == Endpoint{"127.0.0.1", 9500});
  REQUIRE(parse_ok("localhost:0") == Endpoint{"localhost", 0});
  REQUIRE(parse_ok("example.org:65535") == Endpoint{"example.org", 65535});
  REQUIRE(parse_ok("[::1]:5123") == Endpoint{"::1", 5123});
  REQUIRE(parse_ok("[fe80::1%lo]:1") == Endpoint{"fe80::1%lo", 1});
  REQUIRE(parse_ok("*:9500") == Endpoint{"*", 9500});
}

TEST_CASE("endpoint: bad forms are refused with a reason") {
  REQUIRE(parse_err("localhost") == "address 'localhost' has no ':PORT' (expected HOST:PORT)");
  REQUIRE(parse_err(":9500") == "address ':9500' has an empty host");
  REQUIRE(parse_err("host:") == "address 'host:' has port '', expected a number from 0 to 65535");
  REQUIRE(parse_err("host:http") == "address 'host:http' has port 'http', expected a number from 0 to 65535");
  REQUIRE(parse_err("host:65536") == "address 'host:65536' has port 65536, above 65535");
  REQUIRE(parse_err("host:-1").find("'-1'") != std::string::npos);
  REQUIRE(parse_err("::1:80") == "address '::1:80' has an IPv6 host without brackets (write [HOST]:PORT)");
  REQUIRE(parse_err("[::1:80") == "address '[::1:80' opens '[' without a closing ']'");
  REQUIRE(parse_err("[::1]80") == "address '[::1]80' needs ':PORT' after ']'");
  REQUIRE(parse_err("[]:80") == "address '[]:80' has an empty host");
}

TEST_CASE("endpoint: peers print numerically, IPv6 in brackets") {
  REQUIRE(appcom::format_endpoint("127.0.0.1", 5123) == "127.0.0.1:5123");
  REQUIRE(appcom::format_endpoint("::1", 5123) == "[::1]:5123");
  sockaddr_in in{};
  in.sin_family = AF_INET;
  in.sin_port = htons(5123);
  inet_pton(AF_INET, "127.0.0.1", &in.sin_addr);
  REQUIRE(appcom::format_peer(reinterpret_cast<sockaddr*>(&in)) == "127.0.0.1:5123");
  sockaddr_in6 in6{};
  in6.sin6_family = AF_INET6;
  in6.sin6_port = htons(9500);
  inet_pton(AF_INET6, "::1", &in6.sin6_addr);
  REQUIRE(appcom::format_peer(reinterpret_cast<sockaddr*>(&in6)) == "[::1]:9500");
}
