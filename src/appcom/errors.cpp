// The appcom error category and the one place error messages are worded.
#include "appcom/errors.hpp"

namespace appcom {
namespace {

class Category : public std::error_category {
 public:
  const char* name() const noexcept override { return "appcom"; }
  std::string message(int code) const override {
    switch (static_cast<errc>(code)) {
      case errc::write_failed: return "write failed";
      case errc::read_failed: return "read failed";
      case errc::read_header_too_small: return "read header too small";
      case errc::wrote_header_too_small: return "wrote header too small";
      case errc::read_data_too_small: return "read data too small";
      case errc::wrote_data_too_small: return "wrote data too small";
      case errc::data_too_large: return "data too large";
      case errc::data_type_mismatch: return "data type mismatch";
      case errc::unknown_host: return "unknown host";
      case errc::no_stream_socket: return "no stream socket";
      case errc::bind_failed: return "bind failed";
      case errc::listen_failed: return "listen failed";
      case errc::accept_failed: return "accept failed";
      case errc::connect_failed: return "connect failed";
      case errc::bad_magic: return "bad magic";
      case errc::bad_version: return "bad version";
      case errc::truncated_frame: return "truncated frame";
      case errc::connection_closed: return "connection closed";
      case errc::connect_timeout: return "connect timeout";
      case errc::reply_timeout: return "reply timeout";
      case errc::receive_timeout: return "receive timeout";
      case errc::flush_timeout: return "flush timeout";
      case errc::output_buffer_full: return "output buffer full";
      case errc::bad_endpoint: return "bad endpoint";
      case errc::send_too_large: return "send too large";
    }
    return "unknown appcom error " + std::to_string(code);
  }
};

// How each code reads with the peer in it: "<before> <peer><after>".
struct Wording {
  const char* before;
  const char* after;
};

Wording wording(errc e) {
  switch (e) {
    case errc::write_failed: return {"write to", " failed"};
    case errc::read_failed: return {"read from", " failed"};
    case errc::read_header_too_small: return {"short header read from", ""};
    case errc::wrote_header_too_small: return {"short header written to", ""};
    case errc::read_data_too_small: return {"short payload read from", ""};
    case errc::wrote_data_too_small: return {"short payload written to", ""};
    case errc::data_too_large: return {"frame from", " too large"};
    case errc::data_type_mismatch: return {"frame from", " has unknown flags"};
    case errc::unknown_host: return {"unknown host", ""};
    case errc::no_stream_socket: return {"cannot create a stream socket for", ""};
    case errc::bind_failed: return {"cannot bind", ""};
    case errc::listen_failed: return {"cannot listen on", ""};
    case errc::accept_failed: return {"cannot accept on", ""};
    case errc::connect_failed: return {"cannot connect to", ""};
    case errc::bad_magic: return {"stream from", " is not appcom (bad magic)"};
    case errc::bad_version: return {"frame from", " has an unsupported version"};
    case errc::truncated_frame: return {"frame from", " truncated at end of stream"};
    case errc::connection_closed: return {"connection to", " closed"};
    case errc::connect_timeout: return {"timed out connecting to", ""};
    case errc::reply_timeout: return {"no reply from", " in time"};
    case errc::receive_timeout: return {"nothing received from", " in time"};
    case errc::flush_timeout: return {"output to", " not drained in time"};
    case errc::output_buffer_full: return {"output to", " over the buffer limit (peer not reading)"};
    case errc::bad_endpoint: return {"bad address", ""};
    case errc::send_too_large: return {"frame to", " too large"};
  }
  return {"error with", ""};
}

}  // namespace

const std::error_category& appcom_category() noexcept {
  static const Category c;
  return c;
}

std::error_code make_error_code(errc e) noexcept { return {static_cast<int>(e), appcom_category()}; }

std::string describe_error(std::error_code ec, const std::string& peer, const std::string& detail) {
  std::string s = "appcom: ";
  if (ec.category() == appcom_category()) {
    Wording w = wording(static_cast<errc>(ec.value()));
    s += w.before;
    s += ' ';
    s += peer;
    s += w.after;
  } else {
    s += peer + ": " + ec.message();
  }
  if (!detail.empty()) s += ": " + detail;
  return s;
}

}  // namespace appcom
