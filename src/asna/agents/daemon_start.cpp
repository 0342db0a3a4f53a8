// Starting asnd for a new user: no setup, no running daemon needed beforehand.
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <tcl.h>

#include "appcom/endpoint.hpp"
#include "client_secret.hpp"
#include "daemon_client.hpp"
#include "note.hpp"

namespace asna {

// An address is ours if it is loopback or a socket can be bound to it.
bool is_local_address(const std::string& host) {
    addrinfo hints{};
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* res = nullptr;
    if (getaddrinfo(host.c_str(), nullptr, &hints, &res) != 0) return false;
    bool local = false;
    for (addrinfo* ai = res; ai != nullptr && !local; ai = ai->ai_next) {
        int fd = socket(ai->ai_family, SOCK_STREAM, 0);
        if (fd < 0) continue;
        if (ai->ai_family == AF_INET) reinterpret_cast<sockaddr_in*>(ai->ai_addr)->sin_port = 0;
        if (ai->ai_family == AF_INET6) reinterpret_cast<sockaddr_in6*>(ai->ai_addr)->sin6_port = 0;
        local = bind(fd, ai->ai_addr, ai->ai_addrlen) == 0;
        ::close(fd);
    }
    freeaddrinfo(res);
    return local;
}

namespace {

// asnd beside asna's own executable, the real file (a symlink to asna, on
// PATH say, does not count: asnd is beside the file it points to).
std::string daemon_program() {
    std::error_code ec;
    std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) {
        const char* name = Tcl_GetNameOfExecutable();
        self = name != nullptr && *name != 0 ? std::filesystem::path(name) : std::filesystem::current_path() / "asna";
    }
    return (self.parent_path() / "asnd").string();
}

// The daemon outlives this asna, so its log (and the process logs of the
// registries it spawns) goes beside the registries' own logs, in
// ASN_LOG_DIR: asnd@PORT.log, a name no registry's logs can take ('@' is
// not allowed in a registry name). Empty, with why, when that folder cannot be made: the
// registries could not write their logs there either.
std::string daemon_log(std::uint16_t port, std::string& why) {
    const char* env = std::getenv("ASN_LOG_DIR");
    const std::filesystem::path dir = env != nullptr && *env != 0 ? env : "asn-logs";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    const std::filesystem::path abs = ec ? dir : std::filesystem::absolute(dir, ec);
    if (ec) {
        why = "cannot start the daemon: cannot make its log folder " + dir.string() +
              " (ASN_LOG_DIR): " + ec.message();
        return {};
    }
    return (abs / ("asnd@" + std::to_string(port) + ".log")).string();
}

}  // namespace

bool start_daemon(const std::string& host, std::uint16_t port, std::string& why) {
    const std::string program = daemon_program();
    if (access(program.c_str(), X_OK) != 0) {
        why = "cannot start the daemon: " + program + ": " + std::strerror(errno);
        return false;
    }
    const std::string listen = appcom::format_endpoint(host, port);
    // The daemon then asks asna's own secret of every connection, and hands it to its registries.
    std::vector<const char*> argv = {program.c_str(), "--listen", listen.c_str()};
    if (!client_secret_file().empty()) {
        argv.push_back("--secret-file");
        argv.push_back(client_secret_file().c_str());
    }
    const std::string log = daemon_log(port, why);
    if (log.empty()) return false;
    argv.push_back("--log");
    argv.push_back(log.c_str());
    argv.push_back(nullptr);
    // What asnd says before it detaches (why it cannot start) goes into the error. With a log
    // file the detached daemon's stderr is /dev/null, so nothing holds the pipe once it runs.
    int said[2] = {-1, -1};
    if (pipe2(said, O_CLOEXEC) != 0) said[0] = said[1] = -1;
    const pid_t pid = fork();
    if (pid < 0) {
        why = std::string("cannot start the daemon: fork: ") + std::strerror(errno);
        if (said[0] >= 0) {
            ::close(said[0]);
            ::close(said[1]);
        }
        return false;
    }
    if (pid == 0) {
        // asnd prints the address it listens on; that line is not the script's output.
        const int null = ::open("/dev/null", O_WRONLY);
        if (null >= 0) dup2(null, STDOUT_FILENO);
        if (said[1] >= 0) dup2(said[1], STDERR_FILENO);
        execv(program.c_str(), const_cast<char* const*>(argv.data()));
        _exit(127);
    }
    if (said[1] >= 0) ::close(said[1]);
    // asnd daemonizes: this process exits once the daemon listens.
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::string told;
    if (said[0] >= 0) {
        fcntl(said[0], F_SETFL, O_NONBLOCK);  // never wait here for a daemon that keeps it
        char buf[512];
        for (ssize_t n; (n = read(said[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR);)
            if (n > 0) told.append(buf, static_cast<std::size_t>(n));
        ::close(said[0]);
        while (!told.empty() && (told.back() == '\n' || told.back() == ' ')) told.pop_back();
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::string command;
        for (const char* a : argv)
            if (a != nullptr) command += (command.empty() ? "" : " ") + std::string(a);
        why = "the daemon " + command + " failed to start (exit status " +
              std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)) +
              (told.empty() ? "" : ": " + told) + ")";
        return false;
    }
    // The daemon runs on after this asna: the user is told it is there, and where its log is.
    note("asna: no daemon answered at %s, so asna started one there; it keeps running after asna "
         "exits (its log: %s)\n",
         listen.c_str(), log.c_str());
    if (!told.empty()) note("%s\n", told.c_str());  // what asnd warned of: no asnr beside it, say
    return true;
}

}  // namespace asna
