// bench-asnd: ASND-registry-info requests per second for registries asnd
// already knows (each answer costs asnd an ASNR-info round trip to the
// registry), one request at a time on one connection, over 3 registries in
// turn; and the same with a new connection per request. Prints figures,
// asserts nothing.
#include <cstdio>
#include <string>

#include "../command_line.hpp"
#include "appcom/connection.hpp"
#include "daemons.hpp"

using namespace asn::bench;

namespace {

double rate(appcom::Connection* shared, std::uint16_t port, double seconds) {
  const char* names[] = {"known-a", "known-b", "known-c"};
  long n = 0;
  const auto t0 = Clock::now();
  while (seconds_since(t0) < seconds) {
    std::unique_ptr<appcom::Connection> own;
    appcom::Connection* c = shared;
    if (!c) {
      std::error_code ec;
      std::string why;
      own = appcom::Connection::connect("127.0.0.1", port, std::chrono::seconds(5), ec, &why);
      if (!own) die(why);
      c = own.get();
    }
    appcom::Frame q, r;
    q.flags = appcom::kString | appcom::kReplyExpected;
    q.payload = std::string("ASND-registry-info ") + names[n % 3];
    if (auto ec = c->request(q, r, std::chrono::seconds(10))) die(c->describe(ec));
    if (r.has(appcom::kError)) die(r.payload);
    ++n;
  }
  return static_cast<double>(n) / seconds_since(t0);
}

}  // namespace

int main(int argc, char** argv) {
  asn::bench::command_line(argc, argv, "bench-asnd", "ASND-registry-info requests/s for registries asnd knows, on one connection and with a\nnew connection per request. Medians of 5 runs.");
  Asnd asnd;
  for (const char* n : {"known-a", "known-b", "known-c"}) asnd.locate(n);
  std::error_code ec;
  std::string why;
  auto c = appcom::Connection::connect("127.0.0.1", asnd.port(), std::chrono::seconds(5), ec, &why);
  if (!c) die(why);
  std::vector<double> one, fresh;
  for (int i = 0; i < 5; ++i) {
    one.push_back(rate(c.get(), asnd.port(), 0.4));
    fresh.push_back(rate(nullptr, asnd.port(), 0.4));
  }
  std::printf("bench-asnd: ASND-registry-info for known registries: %.0f requests/s on one connection, "
              "%.0f/s with a new connection each (medians of 5 runs of 0.4 s)\n",
              median(one), median(fresh));
  result("asnd.info_per_s", median(one));
  result("asnd.info_per_s_new_connection", median(fresh));
  return 0;
}
