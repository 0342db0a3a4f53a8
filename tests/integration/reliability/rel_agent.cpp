// rel-agent HOST PORT COMMAND...: a real agent process for fault tests.
// Each COMMAND starting ASNR-register- registers a new agent (tags 1, 2,
// ...); any other is sent by the agent registered last. Then it prints "ready",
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
  std::uint32_t tag = 0;
  for (int i = 3; i < argc; ++i) {
    if (std::string(argv[i]).rfind("ASNR-register-", 0) == 0 || tag == 0) ++tag;
    asn::test::Reply r = c.request(tag, argv[i]);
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
