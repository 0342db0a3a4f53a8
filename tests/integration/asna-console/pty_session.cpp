#include "pty_session.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <poll.h>
#include <pty.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <catch2/catch.hpp>

PtySession::PtySession(const std::vector<std::string>& args,
                       const std::map<std::string, std::string>& env) {
    struct winsize size = {};
    size.ws_row = 24;
    size.ws_col = 80;
    pid_ = forkpty(&master_, nullptr, nullptr, &size);
    REQUIRE(pid_ >= 0);
    if (pid_ == 0) {
        for (const auto& [name, value] : env) setenv(name.c_str(), value.c_str(), 1);
        std::vector<char*> argv;
        std::string program = ASN_BIN_DIR "/asna";
        argv.push_back(program.data());
        std::vector<std::string> copies(args);
        for (auto& a : copies) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(program.c_str(), argv.data());
        std::perror("execv asna");
        _exit(127);
    }
}

PtySession::~PtySession() {
    if (status_ < 0 && pid_ > 0) {
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
    }
    if (master_ >= 0) close(master_);
}

void PtySession::send(std::string_view keys) {
    while (!keys.empty()) {
        const ssize_t n = write(master_, keys.data(), keys.size());
        if (n < 0 && errno == EINTR) continue;
        REQUIRE(n > 0);
        keys.remove_prefix(static_cast<std::size_t>(n));
    }
}

// False at end of output (asna closed the terminal).
bool PtySession::read_some(int timeout_ms) {
    struct pollfd p = {master_, POLLIN, 0};
    const int ready = poll(&p, 1, timeout_ms);
    if (ready <= 0) return true;
    char buf[4096];
    const ssize_t n = read(master_, buf, sizeof buf);
    if (n <= 0) return n < 0 && errno == EINTR;
    screen_.append(buf, static_cast<std::size_t>(n));
    return true;
}

void PtySession::expect(std::string_view text, std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        const auto at = screen_.find(text, cursor_);
        if (at != std::string::npos) {
            cursor_ = at + text.size();
            return;
        }
        const bool open = std::chrono::steady_clock::now() < deadline && read_some(100);
        if (!open) {
            FAIL("expected \"" << printable(text) << "\" after offset " << cursor_
                               << "; transcript:\n" << printable(screen_));
        }
    }
}

int PtySession::wait_exit(std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (status_ < 0) {
        int raw = 0;
        const pid_t done = waitpid(pid_, &raw, WNOHANG);
        if (done == pid_) {
            status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
            break;
        }
        if (std::chrono::steady_clock::now() >= deadline) {
            FAIL("asna did not exit; transcript:\n" << printable(screen_));
        }
        read_some(50);
    }
    while (read_some(0) && screen_.size() < (1u << 20)) {
        struct pollfd p = {master_, POLLIN, 0};
        if (poll(&p, 1, 0) <= 0) break;
    }
    return status_;
}

void PtySession::stop(std::chrono::seconds timeout) {
    REQUIRE(kill(pid_, SIGSTOP) == 0);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        int raw = 0;
        const pid_t done = waitpid(pid_, &raw, WNOHANG | WUNTRACED);
        if (done == pid_ && WIFSTOPPED(raw)) return;
        REQUIRE(done == 0);
        if (std::chrono::steady_clock::now() >= deadline) {
            FAIL("asna did not stop; transcript:\n" << printable(screen_));
        }
        read_some(50);
    }
}

void PtySession::resume_as_shell() {
    struct termios mode = {};
    REQUIRE(tcgetattr(master_, &mode) == 0);
    mode.c_lflag |= ICANON | ECHO;
    mode.c_iflag |= ICRNL;
    REQUIRE(tcsetattr(master_, TCSANOW, &mode) == 0);
    REQUIRE(kill(pid_, SIGCONT) == 0);
}

std::string PtySession::printable(std::string_view text) {
    std::string out;
    for (unsigned char c : text) {
        if (c == '\n') {
            out += "\\n\n";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c < 0x20 || c == 0x7f) {
            char code[8];
            std::snprintf(code, sizeof code, "\\x%02x", c);
            out += code;
        } else {
            out += static_cast<char>(c);
        }
    }
    return out;
}
