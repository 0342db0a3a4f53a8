// Fuzzes the frame parser. Beyond "does not crash" it checks two promises:
// any split of the input gives the same frames and the same error, and
// re-encoding the frames gives back exactly the bytes they were parsed from.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "appcom/frame.hpp"
#include "appcom/parser.hpp"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // A small maximum so the fuzzer reaches the oversize path quickly.
  const std::size_t max_payload = 4096;
  const char* p = reinterpret_cast<const char*>(data);

  appcom::Parser whole(max_payload);
  std::vector<appcom::Frame> a;
  std::error_code ea = whole.feed(p, size, a);
  std::error_code fa = whole.finish();

  // The input's own bytes choose the split points.
  appcom::Parser split(max_payload);
  std::vector<appcom::Frame> b;
  std::error_code eb;
  std::size_t at = 0, k = 0;
  while (at < size && !eb) {
    std::size_t n = 1 + data[k++ % size] % 37;
    if (n > size - at) n = size - at;
    eb = split.feed(p + at, n, b);
    at += n;
  }
  std::error_code fb = split.finish();

  check(a == b);
  check(ea == eb);
  check(fa == fb);
  check(whole.error_detail() == split.error_detail());

  std::string again;
  for (const auto& f : a) {
    check(f.payload.size() <= max_payload);
    appcom::encode(f, again);
  }
  check(again.size() <= size);
  check(again == std::string(p, again.size()));
  if (!ea) check(again.size() + whole.buffered() == size);
  return 0;
}
