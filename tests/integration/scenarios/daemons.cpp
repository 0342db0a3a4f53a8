#include "daemons.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <cstring>
#include <fcntl.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <tcl.h>

#include "appcom/connection.hpp"
#include "appcom/endpoint.hpp"

namespace {

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs argv with the environment plus env, in dir; collects stdout+stderr.
Run run(const std::vector<std::string>& argv, const std::vector<std::string>& env, const std::string& dir) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
    const pid_t pid = fork();
    if (pid == 0) {
        dup2(fds[1], 1);
        dup2(fds[1], 2);
        close(fds[0]);
        close(fds[1]);
        int null = open("/dev/null", 0);
        dup2(null, 0);
        if (chdir(dir.c_str()) != 0) _exit(126);
        for (const auto& e : env) putenv(strdup(e.c_str()));
        std::vector<char*> args;
        for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        execv(args[0], args.data());
        _exit(127);
    }
    close(fds[1]);
    Run r;
    char buf[4096];
    ssize_t n;
    while ((n = read(fds[0], buf, sizeof buf)) > 0) r.out.append(buf, static_cast<std::size_t>(n));
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return r;
}

}  // namespace

std::string script(const std::string& name) { return std::string(ASN_SOURCE_DIR) + "/scripts/" + name; }

Daemons::Daemons() {
    std::string pattern = (std::filesystem::temp_directory_path() / ("asn-scenario-" + std::string(6, 'X'))).string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    dir_ = pattern;
    const Run started = run({ASN_BIN_DIR "/asnd", "--listen", "127.0.0.1:0", "--log-dir", dir_,
                             "--log", dir_ + "/asnd.log", "--pidfile", dir_ + "/asnd.pid"},
                            {}, dir_);
    if (started.status != 0) throw std::runtime_error("asnd did not start: " + started.out);
    address_ = started.out.substr(0, started.out.find('\n'));
    pid_ = std::atoi(slurp(dir_ + "/asnd.pid").c_str());
}

std::vector<std::pair<std::string, int>> Daemons::registries() const {
    std::vector<std::pair<std::string, int>> out;
    appcom::Endpoint e;
    std::string err;
    if (!appcom::parse_endpoint(address_, e, err)) return out;
    std::error_code ec;
    auto c = appcom::Connection::connect(e.host, e.port, std::chrono::seconds(5), ec);
    appcom::Frame f;
    f.flags = appcom::kString;
    f.payload = "ASND-list";
    appcom::Frame reply;
    if (!c || c->request(f, reply, std::chrono::seconds(5)) || reply.has(appcom::kError)) return out;
    Tcl_Interp* interp = Tcl_CreateInterp();
    Tcl_Obj* list = Tcl_NewStringObj(reply.payload.c_str(), -1);
    Tcl_IncrRefCount(list);
    int n = 0;
    Tcl_Obj** items = nullptr;
    if (Tcl_ListObjGetElements(interp, list, &n, &items) == TCL_OK) {
        for (int i = 0; i < n; ++i) {
            Tcl_Obj* name = nullptr;
            Tcl_Obj* pid = nullptr;
            int p = 0;
            if (Tcl_ListObjIndex(interp, items[i], 0, &name) == TCL_OK && name != nullptr &&
                Tcl_ListObjIndex(interp, items[i], 3, &pid) == TCL_OK && pid != nullptr &&
                Tcl_GetIntFromObj(interp, pid, &p) == TCL_OK && p > 0) {
                out.emplace_back(Tcl_GetString(name), p);
            }
        }
    }
    Tcl_DecrRefCount(list);
    Tcl_DeleteInterp(interp);
    return out;
}

// Stops the registries this daemon started (they outlive it), then the daemon.
Daemons::~Daemons() {
    for (const auto& [name, pid] : registries()) kill(pid, SIGTERM);
    if (pid_ > 0) kill(pid_, SIGTERM);
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
}

Run Daemons::asna(const std::vector<std::string>& args) const {
    std::vector<std::string> argv = {ASN_BIN_DIR "/asna"};
    argv.insert(argv.end(), args.begin(), args.end());
    return run(argv, {"ASN_DAEMON=" + address_, "ASN_LOG_DIR=" + dir_}, dir_);
}

std::string Daemons::log(const std::string& file) const { return slurp(dir_ + "/" + file); }
