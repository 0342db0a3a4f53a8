// Encoding and incremental parsing, independent of any socket.
#include <catch2/catch.hpp>
#include <random>

#include "appcom/errors.hpp"
#include "appcom/frame.hpp"
#include "appcom/parser.hpp"

using namespace appcom;

namespace {

std::vector<Frame> sample_frames() {
  std::vector<Frame> v;
  std::uint8_t flags[] = {0, kBlocking, kNonBlocking, kString, kReplyExpected, kReply, kError,
                          kReply | kError | kString, kKnownFlags};
  std::uint32_t tags[] = {0, 1, 255, 256, 65536, 0x7fffffff, 0xffffffff};
  std::uint32_t i = 0;
  for (auto f : flags) {
    for (auto t : tags) {
      Frame fr;
      fr.flags = f;
      fr.source = t;
      fr.destination = ~t;
      fr.seq = t ^ 0x5a5a5a5a;
      fr.payload = std::string(i % 7 == 0 ? 0 : i * 13 % 300, static_cast<char>('a' + i % 26));
      if (i % 5 == 0) fr.payload += std::string("\0\xff\n", 3);
      v.push_back(fr);
      ++i;
    }
  }
  return v;
}

std::string encode_all(const std::vector<Frame>& v) {
  std::string s;
  for (auto& f : v) encode(f, s);
  return s;
}

std::string header(std::uint16_t magic, std::uint8_t version, std::uint8_t flags, std::uint32_t len) {
  std::string s;
  s += static_cast<char>(magic >> 8);
  s += static_cast<char>(magic);
  s += static_cast<char>(version);
  s += static_cast<char>(flags);
  for (int sh = 24; sh >= 0; sh -= 8) s += static_cast<char>(len >> sh);
  s += std::string(12, '\0');
  return s;
}

}  // namespace

TEST_CASE("frame: the header is 20 bytes in network byte order") {
  Frame f;
  f.flags = kString | kReplyExpected;
  f.source = 0x01020304;
  f.destination = 0x0a0b0c0d;
  f.seq = 0xdeadbeef;
  f.payload = "hi";
  std::string s;
  encode(f, s);
  REQUIRE(s.size() == kHeaderSize + 2);
  const unsigned char want[] = {0x41, 0x43, 1,    12,   0,    0,    0,    2,    1,    2,    3,
                                4,    0x0a, 0x0b, 0x0c, 0x0d, 0xde, 0xad, 0xbe, 0xef, 'h',  'i'};
  REQUIRE(std::string(reinterpret_cast<const char*>(want), sizeof want) == s);
}

TEST_CASE("frame: every flag and tag survives a round trip") {
  auto frames = sample_frames();
  std::string bytes = encode_all(frames);
  Parser p;
  std::vector<Frame> got;
  REQUIRE(!p.feed(bytes.data(), bytes.size(), got));
  REQUIRE(!p.finish());
  REQUIRE(got == frames);
}

TEST_CASE("frame: one byte at a time gives the same frames as one read") {
  auto frames = sample_frames();
  std::string bytes = encode_all(frames);
  Parser p;
  std::vector<Frame> got;
  for (char c : bytes) REQUIRE(!p.feed(&c, 1, got));
  REQUIRE(p.buffered() == 0);
  REQUIRE(!p.finish());
  REQUIRE(got == frames);
}

TEST_CASE("frame: random splits give the same frames") {
  auto frames = sample_frames();
  std::string bytes = encode_all(frames);
  std::mt19937 rng(12345);
  for (int round = 0; round < 50; ++round) {
    Parser p;
    std::vector<Frame> got;
    std::size_t at = 0;
    while (at < bytes.size()) {
      std::size_t n = std::min<std::size_t>(bytes.size() - at, rng() % 600);
      REQUIRE(!p.feed(bytes.data() + at, n, got));
      at += n;
    }
    REQUIRE(!p.finish());
    REQUIRE(got == frames);
  }
}

TEST_CASE("frame: make_reply swaps the tags and keeps the seq") {
  Frame req;
  req.flags = kString | kReplyExpected;
  req.source = 7;
  req.destination = 9;
  req.seq = 42;
  Frame r = make_reply(req, "ok");
  REQUIRE(r.flags == (kReply | kString));
  REQUIRE(r.source == 9);
  REQUIRE(r.destination == 7);
  REQUIRE(r.seq == 42);
  REQUIRE(r.payload == "ok");
  REQUIRE(make_reply(req, "bad", true).has(kError));
}

TEST_CASE("parser: an oversized length is refused as soon as the length arrives") {
  Parser p;
  std::string h = header(kMagic, kVersion, 0, 9999999);
  std::vector<Frame> got;
  auto ec = p.feed(h.data(), 8, got);  // only magic..length
  REQUIRE(ec == errc::data_too_large);
  REQUIRE(p.error_detail() == "9999999 > 1048576 bytes");
  // The error sticks.
  REQUIRE(p.feed("x", 1, got) == errc::data_too_large);
  REQUIRE(p.finish() == errc::data_too_large);
}

TEST_CASE("parser: the maximum payload is configurable and inclusive") {
  Parser p(16);
  std::vector<Frame> got;
  Frame ok;
  ok.payload = std::string(16, 'x');
  std::string s;
  encode(ok, s);
  REQUIRE(!p.feed(s.data(), s.size(), got));
  REQUIRE(got.size() == 1);
  Frame big;
  big.payload = std::string(17, 'x');
  s.clear();
  encode(big, s);
  REQUIRE(p.feed(s.data(), s.size(), got) == errc::data_too_large);
  REQUIRE(p.error_detail() == "17 > 16 bytes");
}

TEST_CASE("parser: garbage is refused at its first byte") {
  Parser p;
  std::vector<Frame> got;
  REQUIRE(p.feed("G", 1, got) == errc::bad_magic);
  REQUIRE(p.error_detail().find("0x47") != std::string::npos);
  Parser q;
  REQUIRE(q.feed("AX", 2, got) == errc::bad_magic);
  REQUIRE(q.error_detail() == "magic 0x4158, expected 0x4143");
  REQUIRE(got.empty());
}

TEST_CASE("parser: frames before a bad header are still delivered") {
  Frame f;
  f.payload = "first";
  std::string s;
  encode(f, s);
  s += header(kMagic, 2, 0, 0);
  Parser p;
  std::vector<Frame> got;
  REQUIRE(p.feed(s.data(), s.size(), got) == errc::bad_version);
  REQUIRE(p.error_detail() == "version 2, this side speaks 1");
  REQUIRE(got.size() == 1);
  REQUIRE(got[0].payload == "first");
}

TEST_CASE("parser: unknown flag bits are a data type mismatch") {
  std::string s = header(kMagic, kVersion, 0x80, 0);
  Parser p;
  std::vector<Frame> got;
  REQUIRE(p.feed(s.data(), s.size(), got) == errc::data_type_mismatch);
  REQUIRE(p.error_detail() == "flags 0x80 include unknown bits");
}

TEST_CASE("parser: end of stream inside a frame is a truncated frame") {
  Frame f;
  f.payload = "0123456789";
  std::string s;
  encode(f, s);
  SECTION("inside the header") {
    Parser p;
    std::vector<Frame> got;
    REQUIRE(!p.feed(s.data(), 12, got));
    REQUIRE(p.finish() == errc::truncated_frame);
    REQUIRE(p.error_detail() == "stream ended after 12 of 20 header bytes");
  }
  SECTION("inside the payload") {
    Parser p;
    std::vector<Frame> got;
    REQUIRE(!p.feed(s.data(), kHeaderSize + 3, got));
    REQUIRE(got.empty());
    REQUIRE(p.finish() == errc::truncated_frame);
    REQUIRE(p.error_detail() == "stream ended after 3 of 10 payload bytes");
  }
  SECTION("between frames is a clean end") {
    Parser p;
    std::vector<Frame> got;
    REQUIRE(!p.feed(s.data(), s.size(), got));
    REQUIRE(!p.finish());
    REQUIRE(got.size() == 1);
  }
}
