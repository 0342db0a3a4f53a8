// Both list forms of the thesis, and the errors for malformed lists.
#include <catch2/catch.hpp>

#include <tcl.h>

#include "asn/dispatcher/pv_list.hpp"

namespace {

asn::net::PvList parse(const char* text, std::string* err_out = nullptr) {
  Tcl_FindExecutable(nullptr);
  Tcl_Interp* i = Tcl_CreateInterp();
  Tcl_Obj* o = Tcl_NewStringObj(text, -1);
  Tcl_IncrRefCount(o);
  asn::net::PvList out;
  std::string err;
  bool ok = asn::reg::parse_pv_list(i, o, "condition list", out, err);
  Tcl_DecrRefCount(o);
  Tcl_DeleteInterp(i);
  if (err_out) *err_out = ok ? "" : err;
  return out;
}

using PV = asn::net::PvPair;

}  // namespace

TEST_CASE("plain and wrapped lists give the same pairs") {
  auto want = asn::net::PvList{PV{"a", "T"}, PV{"b", "F"}};
  CHECK(parse("{a T} {b F}") == want);
  CHECK(parse("{{a T} {b F}}") == want);
  CHECK(parse("{{{a T} {b F}}}") == want);  // one more level than the thesis used, as asna takes it
  CHECK(parse("{a T}") == asn::net::PvList{PV{"a", "T"}});
  CHECK(parse("{{a T}}") == asn::net::PvList{PV{"a", "T"}});
  CHECK(parse("").empty());
  CHECK(parse("{}").empty());
  CHECK(parse("{{}}").empty());  // the thesis' {{{}}} for an empty list, once Tcl has read it
}

TEST_CASE("a single bare pair is one pair, as asna takes it") {
  CHECK(parse("a T") == asn::net::PvList{PV{"a", "T"}});
  CHECK(parse("door-is-open F") == asn::net::PvList{PV{"door-is-open", "F"}});
  std::string err;
  parse("a T F", &err);
  CHECK(err.find("element 1 \"a\" is not a {proposition value} pair") != std::string::npos);
}

TEST_CASE("malformed lists are refused naming the element") {
  std::string err;
  parse("{a T} {b}", &err);
  CHECK(err.find("element 2 \"b\"") != std::string::npos);
  parse("{a T} {b F G}", &err);
  CHECK(err.find("is not a {proposition value} pair") != std::string::npos);
  parse("{a T", &err);
  CHECK(err.find("malformed condition list") != std::string::npos);
}

TEST_CASE("a name holds no space or control character past ASCII either") {
  std::string err;
  // The C1 controls and Unicode's other spaces look like a blank, or break a line, in every log.
  for (const char* bad : {"a\xc2\x85z", "a\xc2\x80z", "a\xc2\x9fz", "a\xc2\xa0z", "a\xe1\x9a\x80z", "a\xe2\x80\x80z",
                          "a\xe2\x80\x8az", "a\xe2\x80\xa8z", "a\xe2\x80\xa9z", "a\xe2\x80\xafz", "a\xe2\x81\x9fz",
                          "a\xe3\x80\x80z"}) {
    INFO(bad);
    CHECK_FALSE(asn::reg::check_name(bad, "proposition", err));
    CHECK(err.find("contains a space or a control character") != std::string::npos);
  }
  // The error shows such a character escaped, as it shows a control byte.
  asn::reg::check_name("a\xc2\xa0z", "proposition", err);
  CHECK(err.rfind("proposition \"a\\u00a0z\" contains a space", 0) == 0);
  asn::reg::check_name("a\xe2\x80\xa8z\tq", "value", err);
  CHECK(err.rfind("value \"a\\u2028z\\x09q\" contains", 0) == 0);
  // Every other character is a name's, UTF-8 beyond the BMP too.
  for (const char* good : {"\xc3\xbcn\xc3\xaf-\xe6\x8a\x80\xe8\x83\xbd", "\xf0\x9f\x98\x80", "a\xc2\xa1z", "-body", "--",
                           "1e3", "a=b", "a$b", "a'b`c"}) {
    INFO(good);
    CHECK(asn::reg::check_name(good, "proposition", err));
  }
}
