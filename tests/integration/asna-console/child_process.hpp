#pragma once
// Runs the real asna binary with pipes for stdin, stdout and stderr.
#include <map>
#include <string>
#include <vector>

struct Outcome {
    int status = -1;  // exit status, or 128+N for signal N
    std::string out;
    std::string err;
};

// Starts ASN_BIN_DIR/asna with args, feeds it input and closes its stdin, collects its output
// until it exits. Fails the test if it runs longer than a minute.
Outcome run_asna(const std::vector<std::string>& args, const std::string& input = {},
                 const std::map<std::string, std::string>& env = {});
