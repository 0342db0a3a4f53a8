#pragma once
// Runs the real asna binary with pipes for stdin, stdout and stderr.
#include <map>
#include <string>
#include <utility>
#include <vector>

struct Outcome {
    int status = -1;  // exit status, or 128+N for signal N
    std::string out;
    std::string err;
};

// Each {text, reply}: once stdout holds text, reply is written to asna's stdin.
using Replies = std::vector<std::pair<std::string, std::string>>;

// Starts ASN_BIN_DIR/asna with args, feeds it input (and the replies, each when its text is
// on stdout) and closes its stdin, collects its output until it exits. Fails the test if it
// runs longer than a minute.
Outcome run_asna(const std::vector<std::string>& args, const std::string& input = {},
                 const std::map<std::string, std::string>& env = {}, const Replies& replies = {});
