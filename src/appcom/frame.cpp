// Frame encoding: the header written field by field in network byte order.
#include "appcom/frame.hpp"

namespace appcom {
namespace {

void put16(std::string& out, std::uint16_t v) {
  out.push_back(static_cast<char>(v >> 8));
  out.push_back(static_cast<char>(v));
}

void put32(std::string& out, std::uint32_t v) {
  out.push_back(static_cast<char>(v >> 24));
  out.push_back(static_cast<char>(v >> 16));
  out.push_back(static_cast<char>(v >> 8));
  out.push_back(static_cast<char>(v));
}

}  // namespace

void encode(const Frame& f, std::string& out) {
  out.reserve(out.size() + kHeaderSize + f.payload.size());
  put16(out, kMagic);
  out.push_back(static_cast<char>(kVersion));
  out.push_back(static_cast<char>(f.flags));
  put32(out, static_cast<std::uint32_t>(f.payload.size()));
  put32(out, f.source);
  put32(out, f.destination);
  put32(out, f.seq);
  out += f.payload;
}

Frame make_reply(const Frame& request, std::string payload, bool error) {
  Frame r;
  r.flags = static_cast<std::uint8_t>(kReply | (error ? kError : 0) | (request.flags & kString));
  r.source = request.destination;
  r.destination = request.source;
  r.seq = request.seq;
  r.payload = std::move(payload);
  return r;
}

}  // namespace appcom
