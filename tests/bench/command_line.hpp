// What every benchmark's command line shares: --help and --version (exit 0), and exit status 2
// with the usage for words it does not take. A benchmark with options of its own reads them
// after this.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "asn/version.hpp"

namespace asn::bench {

// usage: "bench-x [--only NAME]"; about: what it measures, printed by --help; takes_options:
// the program reads arguments of its own (and refuses bad ones itself).
inline void command_line(int argc, char** argv, const char* usage, const char* about,
                         bool takes_options = false) {
  const std::string name = std::string(usage).substr(0, std::string(usage).find(' '));
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("usage: %s\n       %s --help | --version\n\n%s\n", usage, name.c_str(), about);
    std::exit(0);
  }
  if (argc == 2 && std::string(argv[1]) == "--version") {
    std::printf("%s %s\n", name.c_str(), asn::kVersion);
    std::exit(0);
  }
  if (argc > 1 && !takes_options) {
    std::fprintf(stderr, "%s: unknown argument '%s' (try '%s --help')\n", name.c_str(), argv[1],
                 name.c_str());
    std::exit(2);
  }
}

}  // namespace asn::bench
