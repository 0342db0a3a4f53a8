// Bytes out, flushed at the end of each record unless the owner flushes.
#include "asn/logs/sink.hpp"

namespace asn::logs {

void Sink::put(std::string_view bytes) {
  if (file_) {
    std::fwrite(bytes.data(), 1, bytes.size(), file_);
  } else if (out_) {
    out_->write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
}

void Sink::end() {
  if (!flush_each_line_) return;
  if (file_) std::fflush(file_);
  else if (out_) out_->flush();
}

void Sink::line(std::string_view text) {
  put(text);
  put("\n");
  end();
}

void reset_buffer(std::string& buf) {
  // Kept while records keep needing a good part of it.
  constexpr std::size_t kKeep = std::size_t{1} << 20;
  if (buf.capacity() > kKeep && buf.size() < buf.capacity() / 4) std::string().swap(buf);
  else buf.clear();
}

}  // namespace asn::logs
