#pragma once
// asna's command line.
#include <string>
#include <vector>

namespace asna {

struct Options {
    enum class Action { run, help, version, bad };
    Action action = Action::run;
    std::string file;               // script to source; empty: none
    std::vector<std::string> args;  // the script's argv
    bool interactive = false;       // -i: the console after the script
    std::string secret_file;        // --secret-file: becomes ASN_SECRET_FILE
    std::string error;              // what was wrong, for Action::bad
};

Options parse_options(int argc, char** argv);

// The --help text.
const char* usage();

}  // namespace asna
