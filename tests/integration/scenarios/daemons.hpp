#pragma once
// A private asnd on a free port, its registries' logs in a temporary folder, and asna runs
// against it; everything it started is stopped at the end.
#include <string>
#include <vector>

struct Run {
    int status = -1;  // exit status, or 128+N for signal N
    std::string out;  // stdout and stderr together
};

class Daemons {
public:
    Daemons();
    ~Daemons();
    Daemons(const Daemons&) = delete;
    Daemons& operator=(const Daemons&) = delete;

    const std::string& address() const { return address_; }  // "127.0.0.1:PORT"
    const std::string& log_dir() const { return dir_; }

    // Runs ASN_BIN_DIR/asna with args (in the temporary folder), ASN_DAEMON set to this daemon.
    Run asna(const std::vector<std::string>& args) const;

    // {name, pid} of every live registry of this daemon (ASND-list).
    std::vector<std::pair<std::string, int>> registries() const;

    // The text of a registry's file in the log folder, e.g. "dude-take1.jsonl".
    std::string log(const std::string& file) const;

private:
    std::string dir_;
    std::string address_;
    int pid_ = -1;
};

// The script's path in the source tree, e.g. script("dude-take1.tcl").
std::string script(const std::string& name);
