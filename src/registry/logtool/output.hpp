// What kind of picture the user asked for, from the output file's name.
#pragma once

#include <string>

namespace asn::logtool {

enum class Format { png, svg, dot };

// ".png", ".svg" (and ".dot" when allow_dot), case-insensitive; anything
// else is a UsageError naming the accepted endings.
Format format_of(const std::string& path, bool allow_dot);

// Checks the output file can be written before any work is done.
void check_writable(const std::string& path);

// After rendering: the file exists and is not empty, else Failure.
void check_written(const std::string& path, const std::string& program);

}  // namespace asn::logtool
