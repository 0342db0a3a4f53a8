// The incremental parser. Header fields are checked as soon as their bytes
// are in, so a bad stream is refused without waiting for more of it.
#include "appcom/parser.hpp"

#include <cstdio>

#include "appcom/errors.hpp"

namespace appcom {
namespace {

std::uint16_t get16(const unsigned char* p) { return static_cast<std::uint16_t>(p[0] << 8 | p[1]); }

std::uint32_t get32(const unsigned char* p) {
  return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | p[3];
}

std::string hex(unsigned v, int digits) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%0*x", digits, v);
  return b;
}

}  // namespace

Parser::Parser(std::size_t max_payload) : max_payload_(max_payload) {}

std::error_code Parser::fail(std::error_code ec, std::string detail) {
  error_ = ec;
  detail_ = std::move(detail);
  return ec;
}

// Checks whatever part of the header at pos_ has arrived.
std::error_code Parser::check_header() {
  const auto* h = reinterpret_cast<const unsigned char*>(buf_.data() + pos_);
  std::size_t have = buf_.size() - pos_;
  if (have >= 1 && h[0] != (kMagic >> 8))
    return fail(errc::bad_magic, "first byte " + hex(h[0], 2) + ", expected " + hex(kMagic >> 8, 2));
  if (have >= 2 && get16(h) != kMagic)
    return fail(errc::bad_magic, "magic " + hex(get16(h), 4) + ", expected " + hex(kMagic, 4));
  if (have >= 3 && h[2] != kVersion)
    return fail(errc::bad_version,
                "version " + std::to_string(h[2]) + ", this side speaks " + std::to_string(kVersion));
  if (have >= 4 && (h[3] & ~kKnownFlags) != 0)
    return fail(errc::data_type_mismatch, "flags " + hex(h[3], 2) + " include unknown bits");
  if (have >= 8 && get32(h + 4) > max_payload_)
    return fail(errc::data_too_large,
                std::to_string(get32(h + 4)) + " > " + std::to_string(max_payload_) + " bytes");
  return {};
}

std::error_code Parser::feed(const char* p, std::size_t n, std::vector<Frame>& out) {
  if (error_) return error_;
  buf_.append(p, n);
  for (;;) {
    if (auto ec = check_header()) return ec;
    std::size_t have = buf_.size() - pos_;
    if (have < kHeaderSize) break;
    const auto* h = reinterpret_cast<const unsigned char*>(buf_.data() + pos_);
    std::uint32_t len = get32(h + 4);
    if (have < kHeaderSize + len) break;
    Frame f;
    f.flags = h[3];
    f.source = get32(h + 8);
    f.destination = get32(h + 12);
    f.seq = get32(h + 16);
    f.payload.assign(buf_, pos_ + kHeaderSize, len);
    out.push_back(std::move(f));
    pos_ += kHeaderSize + len;
  }
  // Drop consumed bytes once they outweigh the rest, so memmoves stay small.
  if (pos_ == buf_.size()) {
    buf_.clear();
    pos_ = 0;
  } else if (pos_ > 4096 && pos_ * 2 > buf_.size()) {
    buf_.erase(0, pos_);
    pos_ = 0;
  }
  return {};
}

std::error_code Parser::finish() {
  if (error_) return error_;
  std::size_t have = buf_.size() - pos_;
  if (have == 0) return {};
  if (have < kHeaderSize)
    return fail(errc::truncated_frame,
                "stream ended after " + std::to_string(have) + " of " + std::to_string(kHeaderSize) +
                    " header bytes");
  const auto* h = reinterpret_cast<const unsigned char*>(buf_.data() + pos_);
  return fail(errc::truncated_frame, "stream ended after " + std::to_string(have - kHeaderSize) +
                                         " of " + std::to_string(get32(h + 4)) + " payload bytes");
}

}  // namespace appcom
