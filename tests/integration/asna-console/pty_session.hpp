#pragma once
// The real asna binary in a real pseudo-terminal: type keys, wait for text on the screen.
#include <chrono>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <sys/types.h>

class PtySession {
public:
    // Starts ASN_BIN_DIR/asna with args, in an 80x24 terminal, with env added to the
    // environment.
    PtySession(const std::vector<std::string>& args, const std::map<std::string, std::string>& env);
    ~PtySession();
    PtySession(const PtySession&) = delete;
    PtySession& operator=(const PtySession&) = delete;

    void send(std::string_view keys);

    // Reads until text appears after the previous match; fails the test with the whole
    // transcript if it does not appear within the timeout.
    void expect(std::string_view text, std::chrono::seconds timeout = std::chrono::seconds(30));

    // Waits for asna to exit and returns its exit status (128+N for signal N); fails the test
    // if it is still running after the timeout.
    int wait_exit(std::chrono::seconds timeout = std::chrono::seconds(30));

    // Stops asna as Ctrl-Z does under a shell (a terminal's Ctrl-Z is not delivered here: asna
    // leads a session of its own, an orphaned process group) and waits until it has stopped;
    // fails the test if it has not within the timeout.
    void stop(std::chrono::seconds timeout = std::chrono::seconds(30));
    // As a shell's fg: the terminal put back in the shell's own mode (lines, echo), then
    // SIGCONT.
    void resume_as_shell();

    // Everything asna wrote so far, and the part after the last match.
    const std::string& transcript() const { return screen_; }
    std::string unmatched() const { return screen_.substr(cursor_); }

    // The transcript with control characters made visible, for failure messages.
    static std::string printable(std::string_view text);

private:
    bool read_some(int timeout_ms);

    pid_t pid_ = -1;
    int master_ = -1;
    int status_ = -1;
    std::string screen_;
    std::size_t cursor_ = 0;
};
