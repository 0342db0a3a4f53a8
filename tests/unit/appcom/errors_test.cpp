#include <catch2/catch.hpp>

#include "appcom/errors.hpp"

using appcom::errc;

TEST_CASE("errors: the thesis' AC_ERRNO numbers are kept") {
  REQUIRE(static_cast<int>(errc::write_failed) == 1);
  REQUIRE(static_cast<int>(errc::data_too_large) == 7);
  REQUIRE(static_cast<int>(errc::unknown_host) == 9);
  REQUIRE(static_cast<int>(errc::connect_failed) == 14);
}

TEST_CASE("errors: codes live in the appcom category with readable names") {
  std::error_code ec = errc::bad_magic;
  REQUIRE(std::string(ec.category().name()) == "appcom");
  REQUIRE(ec.message() == "bad magic");
  REQUIRE(std::error_code(errc::output_buffer_full).message() == "output buffer full");
  REQUIRE(ec != std::make_error_code(std::errc::invalid_argument));
}

TEST_CASE("errors: messages name the peer and the detail") {
  REQUIRE(appcom::describe_error(errc::data_too_large, "127.0.0.1:5123", "9999999 > 1048576 bytes") ==
          "appcom: frame from 127.0.0.1:5123 too large: 9999999 > 1048576 bytes");
  REQUIRE(appcom::describe_error(errc::connect_failed, "[::1]:9", "Connection refused") ==
          "appcom: cannot connect to [::1]:9: Connection refused");
  REQUIRE(appcom::describe_error(errc::connection_closed, "h:1", "") == "appcom: connection to h:1 closed");
}
