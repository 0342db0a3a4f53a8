// The pid file: written once asnd runs as itself, removed when it exits
// (unless another asnd has written its own pid there since).
#pragma once

#include <string>

namespace asnd {

bool write_pidfile(const std::string& path, std::string& err);
void remove_pidfile(const std::string& path);

}  // namespace asnd
