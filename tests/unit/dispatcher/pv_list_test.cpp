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
