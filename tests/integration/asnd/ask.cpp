// asnd-ask ADDRESS REQUEST: sends one request, prints the reply (or
// "error: MESSAGE" with exit status 1). Tests use it as a second client process.
#include <chrono>
#include <cstdio>
#include <string>

#include "appcom/appcom.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: asnd-ask HOST:PORT REQUEST\n");
    return 2;
  }
  appcom::Endpoint ep;
  std::string err;
  if (!appcom::parse_endpoint(argv[1], ep, err)) {
    std::fprintf(stderr, "asnd-ask: %s\n", err.c_str());
    return 2;
  }
  std::error_code ec;
  auto c = appcom::Connection::connect(ep.host, ep.port, std::chrono::seconds{10}, ec, &err);
  if (!c) {
    std::fprintf(stderr, "asnd-ask: %s\n", err.c_str());
    return 2;
  }
  appcom::Frame req, reply;
  req.flags = appcom::kString;
  req.payload = argv[2];
  if ((ec = c->request(req, reply, std::chrono::seconds{60}))) {
    std::fprintf(stderr, "asnd-ask: %s\n", c->describe(ec).c_str());
    return 2;
  }
  bool failed = reply.has(appcom::kError);
  std::printf("%s%s\n", failed ? "error: " : "", reply.payload.c_str());
  return failed ? 1 : 0;
}
