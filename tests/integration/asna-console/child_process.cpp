#include "child_process.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

Outcome run_asna(const std::vector<std::string>& args, const std::string& input,
                 const std::map<std::string, std::string>& env, const Replies& replies) {
    int in[2], out[2], err[2];
    REQUIRE(pipe2(in, O_CLOEXEC) == 0);
    REQUIRE(pipe2(out, O_CLOEXEC) == 0);
    REQUIRE(pipe2(err, O_CLOEXEC) == 0);
    const pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        dup2(in[0], STDIN_FILENO);
        dup2(out[1], STDOUT_FILENO);
        dup2(err[1], STDERR_FILENO);
        for (const auto& [name, value] : env) setenv(name.c_str(), value.c_str(), 1);
        std::string program = ASN_BIN_DIR "/asna";
        std::vector<std::string> copies(args);
        std::vector<char*> argv{program.data()};
        for (auto& a : copies) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(program.c_str(), argv.data());
        std::perror("execv asna");
        _exit(127);
    }
    close(in[0]);
    close(out[1]);
    close(err[1]);
    signal(SIGPIPE, SIG_IGN);  // asna may exit before reading all its input
    std::string to_write = input;
    std::size_t written = 0;
    std::size_t next_reply = 0;
    if (input.empty() && replies.empty()) {
        close(in[1]);
        in[1] = -1;
    }

    Outcome o;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
    bool out_open = true, err_open = true;
    while (out_open || err_open) {
        if (std::chrono::steady_clock::now() >= deadline) {
            kill(pid, SIGKILL);
            waitpid(pid, nullptr, 0);
            FAIL("asna still running after a minute; stdout:\n" << o.out << "\nstderr:\n" << o.err);
        }
        struct pollfd p[3] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}, {in[1], POLLOUT, 0}};
        const bool writing = in[1] >= 0 && written < to_write.size();
        if (poll(p, writing ? 3 : 2, 100) < 0 && errno != EINTR) FAIL("poll failed");
        char buf[4096];
        for (int i = 0; i < 2; ++i) {
            if (!(p[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            const ssize_t n = read(p[i].fd, buf, sizeof buf);
            if (n > 0) {
                (i == 0 ? o.out : o.err).append(buf, static_cast<std::size_t>(n));
            } else if (n == 0) {
                (i == 0 ? out_open : err_open) = false;
            }
        }
        for (; next_reply < replies.size() && o.out.find(replies[next_reply].first) != std::string::npos;
             ++next_reply) {
            to_write += replies[next_reply].second;
        }
        if (writing && (p[2].revents & (POLLOUT | POLLERR | POLLHUP))) {
            const ssize_t n = write(in[1], to_write.data() + written, to_write.size() - written);
            if (n > 0) written += static_cast<std::size_t>(n);
            if (n < 0) written = to_write.size();
        }
        if (in[1] >= 0 && written == to_write.size() && next_reply == replies.size()) {
            close(in[1]);
            in[1] = -1;
        }
    }
    if (in[1] >= 0) close(in[1]);
    close(out[0]);
    close(err[0]);
    int raw = 0;
    waitpid(pid, &raw, 0);
    o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    return o;
}
