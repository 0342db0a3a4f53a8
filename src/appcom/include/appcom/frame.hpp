// One appcom message: a fixed 20-byte header in network byte order and a
// payload. docs/protocol.md gives the layout byte by byte.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace appcom {

inline constexpr std::uint16_t kMagic = 0x4143;  // "AC", the thesis' prefix
inline constexpr std::uint8_t kVersion = 1;
inline constexpr std::size_t kHeaderSize = 20;
inline constexpr std::size_t kDefaultMaxPayload = std::size_t{1} << 20;  // 1 MiB

// Flag bits (thesis AC_MSG_TYPE_* plus reply and error).
enum Flag : std::uint8_t {
  kBlocking = 1,       // the sender waits for this message to be handled
  kNonBlocking = 2,    // the sender carries on
  kString = 4,         // the payload is text
  kReplyExpected = 8,  // answer with a kReply frame carrying the same seq
  kReply = 16,         // this answers the request with the same seq
  kError = 32,         // the reply reports a failure; the payload says why
};
inline constexpr std::uint8_t kKnownFlags = 63;

struct Frame {
  std::uint8_t flags = 0;
  std::uint32_t source = 0;       // sender's agent tag; 0 = the process itself
  std::uint32_t destination = 0;  // receiver's agent tag; 0 = the process itself
  std::uint32_t seq = 0;          // correlates replies with requests; 0 = none
  std::string payload;

  bool has(Flag f) const { return (flags & f) != 0; }
  friend bool operator==(const Frame&, const Frame&) = default;
};

// Appends header + payload to out. Does not check the payload size: senders
// check it against their own maximum (Connection::send does).
void encode(const Frame& f, std::string& out);

// A reply to `request`: tags swapped, same seq, kReply (plus kError if error).
Frame make_reply(const Frame& request, std::string payload, bool error = false);

}  // namespace appcom
