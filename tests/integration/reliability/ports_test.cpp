// Bad input on both daemons' ports, with real processes: truncated frames,
// a slow-loris peer, thousands of idle connections, frames with wrong tags.
// Each time the daemon drops (or answers) the bad peer and keeps serving.
#include <catch2/catch.hpp>

#include <sys/resource.h>

#include <cstring>

#include "appcom/frame.hpp"
#include "appcom/limits.hpp"
#include "appcom/parser.hpp"
#include "rel.hpp"
#include "support/agent_client.hpp"

using asn::test::AgentClient;
using asn::test::Reply;

namespace {

std::string frame_bytes(const std::string& payload, std::uint32_t source = 1, std::uint32_t dest = 0) {
  appcom::Frame f;
  f.flags = appcom::kString | appcom::kReplyExpected;
  f.source = source;
  f.destination = dest;
  f.seq = 1;
  f.payload = payload;
  std::string out;
  appcom::encode(f, out);
  return out;
}

// asnd answers ASND-ping with pong on a fresh connection.
bool asnd_serves(std::uint16_t port) {
  AgentClient c("127.0.0.1", port);
  Reply r = c.request(0, "ASND-ping", std::chrono::seconds(30));
  return r.ok && r.text == "pong";
}

// The frames a raw peer receives until the daemon closes its end.
std::vector<appcom::Frame> frames_until_closed(rel::RawSocket& s) {
  timeval tv{30, 0};
  setsockopt(s.fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  std::string bytes;
  char buf[4096];
  ssize_t n;
  while ((n = ::recv(s.fd, buf, sizeof buf, 0)) > 0) bytes.append(buf, static_cast<std::size_t>(n));
  appcom::Parser p;
  std::vector<appcom::Frame> got;
  p.feed(bytes.data(), bytes.size(), got);
  return got;
}

}  // namespace

TEST_CASE("both daemons answer the whole frames that came before garbage, then close that connection") {
  const std::string garbage = "GET / HTTP/1.0\r\n\r\n";
  rel::Asnd d;
  AgentClient good("127.0.0.1", d.port);  // a well-behaved client all along
  {
    rel::RawSocket s(d.port);
    REQUIRE(s.put(frame_bytes("ASND-ping", 0) + frame_bytes("ASND-list", 0) + garbage));
    auto got = frames_until_closed(s);
    REQUIRE(got.size() == 3);
    CHECK(got[0].has(appcom::kReply));
    CHECK(got[0].payload == "pong");
    CHECK(got[1].payload == "");  // no registry yet
    CHECK(got[2].has(appcom::kError));  // then why the rest was refused
    CHECK(got[2].payload.find("is not appcom (bad magic): first byte 0x47") != std::string::npos);
  }
  CHECK(good.request(0, "ASND-ping").text == "pong");
  CHECK(rel::eventually([&] { return d.log().find("is not appcom (bad magic)") != std::string::npos; }));

  rel::Asnr reg;
  AgentClient agent("127.0.0.1", reg.port);
  REQUIRE(agent.request(1, "ASNR-register-unregistered-agent").ok);
  {
    rel::RawSocket s(reg.port);
    REQUIRE(s.put(frame_bytes("ASNR-register-unregistered-agent") + garbage));
    auto got = frames_until_closed(s);
    REQUIRE(got.size() == 2);
    CHECK(got[0].has(appcom::kReply));
    CHECK_FALSE(got[0].has(appcom::kError));
    CHECK(got[1].has(appcom::kError));
    CHECK(got[1].seq == 0);
    CHECK(got[1].payload.find("is not appcom (bad magic)") != std::string::npos);
  }
  CHECK(agent.request(1, "ASNR-spread-for 2").text == "2");
  CHECK(rel::eventually([&] { return reg.plog().find("is not appcom (bad magic)") != std::string::npos; }));
}

TEST_CASE("asnr: a frame cut short closes that connection only, with a line naming it") {
  rel::Asnr reg;
  AgentClient good("127.0.0.1", reg.port);
  REQUIRE(good.request(1, "ASNR-register-unregistered-agent").ok);
  std::string whole = frame_bytes("ASNR-register-sensor a T");
  for (std::size_t cut : {std::size_t{3}, std::size_t{19}, whole.size() - 1}) {
    {
      rel::RawSocket s(reg.port);
      REQUIRE(s.put(whole.substr(0, cut)));
    }  // closed mid-frame
    CHECK(good.request(1, "ASNR-get n").text == "0");
  }
  CHECK(rel::eventually([&] { return reg.plog().find("truncated at end of stream") != std::string::npos; }));
}

TEST_CASE("asnr: a slow-loris peer is dropped at the frame timeout while others are served") {
  rel::Asnr reg({"--frame-timeout", "1"});
  AgentClient good("127.0.0.1", reg.port);
  REQUIRE(good.request(1, "ASNR-register-unregistered-agent").ok);
  rel::RawSocket loris(reg.port);
  std::string bytes = frame_bytes("ASNR-register-sensor slow T");
  bool dropped = false;
  // One byte a second: the frame would take 45 s; the timeout is 1 s.
  for (std::size_t i = 0; i < 8 && !dropped; ++i) {
    loris.put(bytes.substr(i, 1));
    CHECK(good.request(1, "ASNR-get n").ok);  // served between the bytes
    dropped = loris.closed_by_peer(std::chrono::milliseconds(1000));
  }
  CHECK(dropped);
  CHECK(rel::eventually([&] { return reg.plog().find("within the frame timeout of 1 s (--frame-timeout)") != std::string::npos; }));
  // An idle connection that never started a frame is not a slow-loris.
  rel::RawSocket idle(reg.port);
  CHECK_FALSE(idle.closed_by_peer(std::chrono::milliseconds(2500)));
  CHECK(good.request(1, "ASNR-list-agents").ok);
}

TEST_CASE("asnr: thousands of idle connections meet the connection limit, with a log line") {
  rel::Asnr reg({"--max-connections", "100"});
  AgentClient good("127.0.0.1", reg.port);
  REQUIRE(good.request(1, "ASNR-register-unregistered-agent").ok);
  std::vector<std::unique_ptr<rel::RawSocket>> idle;
  for (int i = 0; i < 2000; ++i) idle.push_back(std::make_unique<rel::RawSocket>(reg.port));
  CHECK(good.request(1, "ASNR-get n").text == "0");  // the one already in is served
  int refused = 0;
  for (auto& s : idle) refused += s->closed_by_peer(std::chrono::milliseconds(20)) ? 1 : 0;
  CHECK(refused >= 1900);  // 99 slots were left beside the control agent's
  CHECK(refused <= 1901);
  CHECK(rel::eventually([&] { return reg.plog().find("the limit (--max-connections)") != std::string::npos; }));
  idle.clear();
  // Room again once they are gone.
  CHECK(rel::eventually([&] {
    AgentClient late("127.0.0.1", reg.port);
    return late.request(9, "ASNR-register-sensor late T", std::chrono::seconds(5)).ok;
  }));
}

TEST_CASE("the connection limit is lowered to fit the descriptor limit") {
  rlimit old{};
  REQUIRE(getrlimit(RLIMIT_NOFILE, &old) == 0);
  rlimit low = old;
  low.rlim_cur = 200;
  REQUIRE(setrlimit(RLIMIT_NOFILE, &low) == 0);
  std::string note;
  std::size_t n = appcom::connection_budget(1024, &note);
  std::size_t fits = appcom::connection_budget(50, nullptr);
  REQUIRE(setrlimit(RLIMIT_NOFILE, &old) == 0);
  CHECK(n == 200 - appcom::kReservedDescriptors);
  CHECK(note.find("lowered from 1024 to 136") != std::string::npos);
  CHECK(fits == 50);
}

TEST_CASE("asnr: frames addressed to a tag other than 0, and tags reused after amputation") {
  rel::Asnr reg;
  AgentClient c("127.0.0.1", reg.port);
  REQUIRE(c.request(1, "ASNR-register-unregistered-agent").ok);
  {
    rel::RawSocket s(reg.port);
    REQUIRE(s.put(frame_bytes("ASNR-register-sensor x T", 1, 5)));
    // The reply is an error frame; the connection stays open and nothing registered.
    CHECK_FALSE(s.closed_by_peer(std::chrono::milliseconds(300)));
  }
  appcom::Frame f;
  f.flags = appcom::kString | appcom::kReplyExpected;
  f.source = 3;
  f.destination = 7;
  f.payload = "ASNR-register-sensor x T";
  appcom::Frame reply;
  REQUIRE_FALSE(c.connection().request(f, reply, std::chrono::seconds(30)));
  CHECK(reply.has(appcom::kError));
  CHECK(reply.payload == "frames to the registry go to tag 0 (the registry itself), not tag 7");
  CHECK(c.request(1, "ASNR-list-agents").text.find(" x ") == std::string::npos);

  REQUIRE(c.request(2, "ASNR-register-sensor door F").ok);
  REQUIRE(c.request(1, "ASNR-amputate door").ok);
  // Tag 2 is forgotten: its old commands are refused as a newcomer's ...
  Reply r = c.request(2, "ASNR-update-sensor-value {door T}");
  CHECK_FALSE(r.ok);
  CHECK(r.text.find("first message from a new agent") != std::string::npos);
  // ... which says what became of its agent (a completion on its way when its skill was
  // amputated used to be told only that a new agent must register first) ...
  CHECK(r.text.find("(this tag's agent, sensor <door>, was amputated: amputated by request; the first message") !=
        std::string::npos);
  // ... and the tag may register afresh, as anything.
  CHECK(c.request(2, "ASNR-register-skill open-door {{door F}} {{door T}}").ok);
  CHECK(c.request(1, "ASNR-list-agents").text.find("open-door") != std::string::npos);
  REQUIRE(c.request(3, "ASNR-register-sensor door F").ok);
  REQUIRE(c.request(1, "ASNR-amputate open-door").ok);
  r = c.request(2, "ASNR-mark-skill-as-completed open-door");
  CHECK_FALSE(r.ok);
  CHECK(r.text.find("(this tag's agent, skill <open-door>, was amputated: amputated by request; the first") !=
        std::string::npos);
  // An agent that left by itself is named too; a tag that never had an agent is told the rule alone.
  REQUIRE(c.request(3, "ASNR-unregister").ok);
  r = c.request(3, "ASNR-update-sensor-value {door T}");
  CHECK(r.text.find("(this tag's agent, sensor <door>, was amputated: unregistered by its agent; the first") !=
        std::string::npos);
  r = c.request(9, "ASNR-update-sensor-value {door T}");
  CHECK(r.text.find("invalid command name \"ASNR-update-sensor-value\" (the first message from a new agent") !=
        std::string::npos);
}

TEST_CASE("asnd: truncated frames, a slow-loris and idle connections past the limit") {
  rel::Asnd d({"--frame-timeout", "1", "--max-connections", "50"});
  REQUIRE(asnd_serves(d.port));
  std::string whole = frame_bytes("ASND-ping", 0);
  {
    rel::RawSocket s(d.port);
    REQUIRE(s.put(whole.substr(0, 10)));
  }
  CHECK(asnd_serves(d.port));
  {
    rel::RawSocket loris(d.port);
    bool dropped = false;
    for (std::size_t i = 0; i < 8 && !dropped; ++i) {
      loris.put(whole.substr(i, 1));
      CHECK(asnd_serves(d.port));
      dropped = loris.closed_by_peer(std::chrono::milliseconds(1000));
    }
    CHECK(dropped);
  }
  std::vector<std::unique_ptr<rel::RawSocket>> idle;
  for (int i = 0; i < 1000; ++i) idle.push_back(std::make_unique<rel::RawSocket>(d.port));
  int refused = 0;
  for (auto& s : idle) refused += s->closed_by_peer(std::chrono::milliseconds(20)) ? 1 : 0;
  CHECK(refused >= 950);
  // The idle ones still open make room: a newcomer is served meanwhile.
  CHECK(asnd_serves(d.port));
  idle.clear();
  CHECK(rel::eventually([&] { return asnd_serves(d.port); }));
  std::string log = d.log();
  CHECK(log.find("truncated at end of stream") != std::string::npos);
  CHECK(log.find("no complete frame within the frame timeout of 1 s (--frame-timeout)") != std::string::npos);
  CHECK(log.find("the limit (--max-connections)") != std::string::npos);
}
