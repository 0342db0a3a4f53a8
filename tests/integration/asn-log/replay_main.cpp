// asn-log-replay EXAMPLE OUT.jsonl: writes one of the thesis' logged runs as
// a registry's JSONL trace, or with --script prints it as an asnr script
// (for trying asn-log by hand and for its docs).
#include <iostream>

#include "replay.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: asn-log-replay cat|dude-take1|dude-take2|dude-take3 OUT.jsonl|--script\n";
    return 2;
  }
  try {
    if (std::string(argv[2]) == "--script") {
      std::cout << asnlog_test::thesis_script(argv[1]);
      return 0;
    }
    std::string why = asnlog_test::replay(argv[1], argv[2]);
    if (why.empty()) return 0;
    std::cerr << "asn-log-replay: " << why << '\n';
  } catch (const std::exception& e) {
    std::cerr << "asn-log-replay: " << e.what() << '\n';
  }
  return 1;
}
