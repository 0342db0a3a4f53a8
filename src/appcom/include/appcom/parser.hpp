// Incremental frame parser: bytes go in however the socket split them,
// whole frames come out. Any split of the same stream gives the same frames.
#pragma once

#include <cstddef>
#include <string>
#include <system_error>
#include <vector>

#include "appcom/frame.hpp"

namespace appcom {

class Parser {
 public:
  explicit Parser(std::size_t max_payload = kDefaultMaxPayload);

  // Appends every complete frame in the bytes seen so far to out. Stops at
  // the first bad header (bad_magic, bad_version, data_too_large,
  // data_type_mismatch); the frames before it are still appended. After an
  // error the parser stays failed and keeps returning the same error.
  std::error_code feed(const char* p, std::size_t n, std::vector<Frame>& out);

  // At EOF: truncated_frame if part of a frame is buffered, else the sticky
  // error if any, else success.
  std::error_code finish();

  // Words for the last error, e.g. "9999999 > 1048576 bytes".
  const std::string& error_detail() const { return detail_; }

  std::size_t buffered() const { return buf_.size() - pos_; }
  std::size_t max_payload() const { return max_payload_; }
  void set_max_payload(std::size_t n) { max_payload_ = n; }

 private:
  std::error_code fail(std::error_code ec, std::string detail);
  std::error_code check_header();

  std::size_t max_payload_;
  std::string buf_;
  std::size_t pos_ = 0;  // start of the first unparsed byte in buf_
  std::error_code error_;
  std::string detail_;
};

}  // namespace appcom
