// Requests are Tcl commands in a string frame. asnd never evaluates them: it
// splits them with Tcl's own list parser, so quoting means what it means in
// Tcl and nothing in a request can run code.
#pragma once

#include <string>
#include <vector>

namespace asnd {

// Splits payload into words as Tcl would. On failure (a NUL byte, unbalanced
// braces or quotes, an empty request) returns false and sets err.
bool split_request(const std::string& payload, std::vector<std::string>& words, std::string& err);

// Joins words into one Tcl list (each word quoted as Tcl needs).
std::string merge_list(const std::vector<std::string>& words);

}  // namespace asnd
