// The appcom error category. The first fourteen codes keep the thesis'
// AC_ERRNO names and numbers so old logs and docs still read true; the rest
// are what a framed, non-blocking TCP library needs on top.
#pragma once

#include <string>
#include <system_error>

namespace appcom {

enum class errc {
  write_failed = 1,        // AC_ERRNO_WRITE_FAILED: send() failed (peer reset, ...)
  read_failed = 2,         // AC_ERRNO_READ_FAILED: recv() failed
  read_header_too_small = 3,   // AC_ERRNO_READ_HEADER_TOO_SMALL
  wrote_header_too_small = 4,  // AC_ERRNO_WROTE_HEADER_TOO_SMALL
  read_data_too_small = 5,     // AC_ERRNO_READ_DATA_TOO_SMALL
  wrote_data_too_small = 6,    // AC_ERRNO_WROTE_DATA_TOO_SMALL
  data_too_large = 7,      // AC_ERRNO_DATA_TOO_LARGE: payload above the maximum
  data_type_mismatch = 8,  // AC_ERRNO_DATA_TYPE_MISMATCH: unknown flag bits
  unknown_host = 9,        // AC_ERRNO_UNKNOWN_HOST: getaddrinfo found nothing
  no_stream_socket = 10,   // AC_ERRNO_NOSTREAM_SOCK: socket() failed
  bind_failed = 11,        // AC_ERRNO_BIND_FAILED
  listen_failed = 12,      // AC_ERRNO_LISTEN_FAILED
  accept_failed = 13,      // AC_ERRNO_ACCEPT_FAILED
  connect_failed = 14,     // AC_ERRNO_CONNECT_FAILED
  bad_magic = 15,          // the stream does not start with the appcom magic
  bad_version = 16,        // a frame of a protocol version this build does not speak
  truncated_frame = 17,    // EOF in the middle of a frame
  connection_closed = 18,  // clean EOF, or use of a closed connection
  connect_timeout = 19,    // no connection within the caller's timeout
  reply_timeout = 20,      // no matching reply within the caller's timeout
  receive_timeout = 21,    // no frame within the caller's timeout
  flush_timeout = 22,      // output not drained within the caller's timeout
  output_buffer_full = 23, // the peer stopped reading: queued output hit the limit
  bad_endpoint = 24,       // a "host:port" string that does not parse
  send_too_large = 25,     // a frame to send above the peer's maximum: refused, not sent
};

const std::error_category& appcom_category() noexcept;
std::error_code make_error_code(errc e) noexcept;

// "appcom: <what> <peer>: <detail>", e.g.
// "appcom: frame from 127.0.0.1:5123 too large: 9999999 > 1048576 bytes".
// Each code words its own <what> around the peer; an empty detail drops the
// trailing ": <detail>". Codes from other categories print their message().
std::string describe_error(std::error_code ec, const std::string& peer, const std::string& detail);

}  // namespace appcom

template <>
struct std::is_error_code_enum<appcom::errc> : std::true_type {};
