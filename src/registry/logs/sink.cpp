// One line out, flushed at once unless the owner flushes.
#include "asn/logs/sink.hpp"

namespace asn::logs {

void Sink::line(std::string_view text) {
  if (file_) {
    std::fwrite(text.data(), 1, text.size(), file_);
    std::fputc('\n', file_);
    if (flush_each_line_) std::fflush(file_);
  } else if (out_) {
    out_->write(text.data(), static_cast<std::streamsize>(text.size()));
    out_->put('\n');
    if (flush_each_line_) out_->flush();
  }
}

}  // namespace asn::logs
