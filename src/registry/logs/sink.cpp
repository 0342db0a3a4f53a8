// One line out, flushed at once.
#include "asn/logs/sink.hpp"

namespace asn::logs {

void Sink::line(std::string_view text) {
  if (file_) {
    std::fwrite(text.data(), 1, text.size(), file_);
    std::fputc('\n', file_);
    std::fflush(file_);
  } else if (out_) {
    out_->write(text.data(), static_cast<std::streamsize>(text.size()));
    out_->put('\n');
    out_->flush();
  }
}

}  // namespace asn::logs
