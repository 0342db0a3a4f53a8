// rel-agent HOST PORT COMMAND...: a real agent process for fault tests.
// It registers one agent per COMMAND (tags 1, 2, ...), prints "ready",
// then answers whatever the registry sends until the connection closes.
// The tests kill it with SIGKILL, or stop it with SIGSTOP so it neither
// reads nor answers.
#include <cstdio>
#include <string>

#include "support/agent_client.hpp"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: rel-agent HOST PORT COMMAND...\n");
    return 2;
  }
  asn::test::AgentClient c(argv[1], static_cast<std::uint16_t>(std::stoi(argv[2])));
  for (int i = 3; i < argc; ++i) {
    asn::test::Reply r = c.request(static_cast<std::uint32_t>(i - 2), argv[i]);
    if (!r.ok) {
      std::fprintf(stderr, "rel-agent: %s: %s\n", argv[i], r.text.c_str());
      return 1;
    }
  }
  std::printf("ready\n");
  std::fflush(stdout);
  while (!c.closed()) c.pump(std::chrono::seconds(1));
  return 0;
}
