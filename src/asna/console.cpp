// Readline calls on_line with each finished line; lines collect until they make a complete
// Tcl command, which is evaluated with the stdin handler removed, so nested event loops
// (vwait, update, waits for agents) never re-enter readline.
#include "console.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <csignal>
#include <cwchar>
#include <fcntl.h>
#include <langinfo.h>
#include <poll.h>
#include <string>
#include <unistd.h>
#include <vector>

#include <readline/history.h>
#include <readline/readline.h>

#include "asna/completion.hpp"
#include "asna/interrupt.hpp"
#include "console_output.hpp"
#include "evaluate.hpp"
#include "history.hpp"

namespace asna {
namespace {

constexpr const char* kPrompt = "asna> ";
constexpr const char* kContinuation = "...> ";

struct State {
    Tcl_Interp* interp = nullptr;
    History* history = nullptr;
    std::string pending;        // lines of an unfinished command
    bool installed = false;     // readline owns the terminal
    bool done = false;
    std::vector<std::string> matches;
    std::size_t next_match = 0;
    std::string keys;           // bytes read from the terminal, for readline to take
    std::size_t next_key = 0;
    std::string started;        // the start of a character whose other bytes are still to come
    bool eof = false;
};
State g;
volatile sig_atomic_t g_prompt_up = 0;  // g.installed, as a signal handler may read it

void on_line(char* line);

// Readline holds the start of a UTF-8 character back until its other bytes come, even when
// an ASCII byte or the end of the line comes first: a byte that is not UTF-8 (a Latin-1
// terminal's é, a stray byte) vanished from its line and turned up in the next one. In a
// UTF-8 locale each byte that begins no valid character is given to readline as the character
// Tcl reads it as in a script or from a pipe, so a line holds what was typed, and only that.
bool utf8_terminal() {
    static const bool utf8 = MB_CUR_MAX > 1 && std::strcmp(nl_langinfo(CODESET), "UTF-8") == 0;
    return utf8;
}

void take_as_tcl_reads(char byte) {
    static Tcl_Encoding utf8 = Tcl_GetEncoding(nullptr, "utf-8");
    Tcl_DString text;
    Tcl_ExternalToUtfDString(utf8, &byte, 1, &text);
    g.keys.append(Tcl_DStringValue(&text), static_cast<std::size_t>(Tcl_DStringLength(&text)));
    Tcl_DStringFree(&text);
}

void take_key(char byte) {
    if (!utf8_terminal() || (g.started.empty() && (byte & 0x80) == 0)) {
        g.keys += byte;
        return;
    }
    g.started += byte;
    std::mbstate_t state{};
    wchar_t wide = 0;
    const std::size_t r = std::mbrtowc(&wide, g.started.data(), g.started.size(), &state);
    if (r == static_cast<std::size_t>(-2)) return;  // the rest is still to come
    if (r != static_cast<std::size_t>(-1)) {
        g.keys += g.started;
        g.started.clear();
        return;
    }
    const std::string rest = g.started.substr(1);
    take_as_tcl_reads(g.started[0]);
    g.started.clear();
    for (char c : rest) take_key(c);
}

// Reads what the terminal has, blocking only when readline asks for a key and none is read.
void read_keys() {
    char buf[4096];
    const ssize_t n = read(STDIN_FILENO, buf, sizeof buf);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) return;
    if (n <= 0) {
        for (char c : std::string(std::move(g.started))) take_as_tcl_reads(c);
        g.started.clear();
        g.eof = true;
        return;
    }
    for (ssize_t i = 0; i < n; ++i) take_key(buf[i]);
}

bool keys_waiting() { return g.next_key < g.keys.size(); }

int next_key(FILE*) {
    while (!keys_waiting() && !g.eof) read_keys();
    if (!keys_waiting()) return EOF;
    const unsigned char c = static_cast<unsigned char>(g.keys[g.next_key++]);
    if (!keys_waiting()) {
        g.keys.clear();
        g.next_key = 0;
    }
    return c;
}

int input_available() {
    pollfd in{STDIN_FILENO, POLLIN, 0};
    return keys_waiting() || poll(&in, 1, 0) > 0 ? 1 : 0;
}

void on_stdin(ClientData, int) {
    finish_output_line();  // a timer's output that ended mid-line, before readline draws
    read_keys();
    while (g.installed && !g.done && (keys_waiting() || g.eof)) rl_callback_read_char();
}

void flush_stdout() {
    if (Tcl_Channel out = Tcl_GetStdChannel(TCL_STDOUT)) Tcl_Flush(out);
}

void show_prompt() {
    flush_stdout();
    rl_callback_handler_install(g.pending.empty() ? kPrompt : kContinuation, on_line);
    g.installed = true;
    g_prompt_up = 1;
}

void release_terminal() {
    if (!g.installed) return;
    rl_callback_handler_remove();
    g.installed = false;
    g_prompt_up = 0;
}

void listen_to_stdin(bool on) {
    if (on) {
        Tcl_CreateFileHandler(STDIN_FILENO, TCL_READABLE, on_stdin, nullptr);
    } else {
        Tcl_DeleteFileHandler(STDIN_FILENO);
    }
}

bool blank(const std::string& text) { return text.find_first_not_of(" \t\n\r") == std::string::npos; }

void on_line(char* line) {
    release_terminal();
    if (line == nullptr) {  // Ctrl-D on an empty line
        std::fputs("\n", stdout);
        std::fflush(stdout);
        g.done = true;
        return;
    }
    if (!g.pending.empty()) g.pending += '\n';
    g.pending += line;
    std::free(line);
    // With the newline the line ended with, as in a script: a backslash at its end goes on.
    if (!Tcl_CommandComplete((g.pending + '\n').c_str())) {
        show_prompt();
        return;
    }
    const std::string command = std::move(g.pending);
    g.pending.clear();
    if (!blank(command)) {
        g.history->add(command);
        listen_to_stdin(false);
        evaluate(g.interp, command, true);
        if (Tcl_GetStdChannel(TCL_STDIN) == nullptr) {  // `close stdin`: no key can come now
            g.done = true;
            return;
        }
        listen_to_stdin(true);
    }
    show_prompt();
}

// Ctrl-C at the prompt: drop the line (and any unfinished command) and start afresh.
void discard_line() {
    if (!g.installed) return;
    rl_free_line_state();
    rl_callback_sigcleanup();
    rl_replace_line("", 0);
    rl_point = rl_end = rl_mark = 0;
    release_terminal();
    std::fputs("^C\n", stdout);
    std::fflush(stdout);
    g.pending.clear();
    g.started.clear();
    using_history();
    show_prompt();
}

// Ctrl-Z stops asna as it stops any program (readline's own signal handling is off: see
// run_console). The shell that resumes it has put the terminal back in its own mode meanwhile,
// and the screen holds the shell's lines: the SIGCONT handler only writes a byte, and the
// console then gives readline the terminal again and draws the prompt and typed text anew.
// (Resumed, asna went on in the shell's mode: keys echoed twice, no prompt, editing keys dead.)
int g_continued[2] = {-1, -1};

void on_sigcont(int) {
    const int saved = errno;
    const char byte = g_prompt_up != 0 ? 1 : 0;
    [[maybe_unused]] ssize_t n = write(g_continued[1], &byte, 1);
    errno = saved;
}

void on_continued(ClientData, int) {
    char buf[64];
    bool at_prompt = false;
    for (ssize_t n; (n = read(g_continued[0], buf, sizeof buf)) > 0;) {
        for (ssize_t i = 0; i < n; ++i) at_prompt = at_prompt || buf[i] != 0;
    }
    // Stopped while a command ran, the terminal was in its usual mode, and the prompt that
    // came after is on screen already.
    if (!at_prompt || !g.installed) return;
    const std::string line(rl_line_buffer, static_cast<std::size_t>(rl_end));
    const int point = rl_point;
    release_terminal();
    show_prompt();
    rl_replace_line(line.c_str(), 0);
    rl_point = point;
    rl_redisplay();
}

void watch_for_continue() {
    if (g_continued[0] < 0) {
        if (pipe2(g_continued, O_CLOEXEC | O_NONBLOCK) != 0) return;
        struct sigaction action = {};
        action.sa_handler = on_sigcont;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESTART;
        sigaction(SIGCONT, &action, nullptr);
    }
    Tcl_CreateFileHandler(g_continued[0], TCL_READABLE, on_continued, nullptr);
}

char* next_match(const char*, int state) {
    if (state == 0) g.next_match = 0;
    if (g.next_match >= g.matches.size()) return nullptr;
    const std::string& word = g.matches[g.next_match++];
    char* copy = static_cast<char*>(std::malloc(word.size() + 1));  // readline frees it
    word.copy(copy, word.size());
    copy[word.size()] = '\0';
    return copy;
}

char** attempt_completion(const char* text, int start, int) {
    const Candidates found = complete_word(g.interp, std::string_view(rl_line_buffer, start), text);
    if (found.files) return nullptr;  // readline's own file-name completion
    rl_attempted_completion_over = 1;
    if (found.words.empty()) return nullptr;
    g.matches = found.words;
    return rl_completion_matches(text, next_match);
}

// `exit` may run while readline holds the terminal (from a timer, say): give it back, and
// end the prompt's line, as Ctrl-D does, so that the shell's prompt does not follow it there.
void on_exit(ClientData) {
    if (!g.installed) return;
    flush_stdout();  // what was printed before the exit goes above the line, as usual
    finish_output_line();
    release_terminal();
    std::fputs("\n", stdout);
    std::fflush(stdout);
}

}  // namespace

int run_console(Tcl_Interp* interp, History& history) {
    g.interp = interp;
    g.history = &history;
    rl_readline_name = "asna";
    rl_catch_signals = 0;  // Ctrl-C is asna's: see interrupt.hpp
    rl_getc_function = next_key;
    rl_input_available_hook = input_available;
    rl_persistent_signal_handlers = 1;  // window resizes while the prompt waits count too
    rl_attempted_completion_function = attempt_completion;
    rl_completer_word_break_characters = " \t\n\"[]{};$";
    history.load();
    set_idle_interrupt_action(discard_line);
    Tcl_CreateExitHandler(on_exit, nullptr);

    redraw_around_output([] { return g.installed; });
    watch_for_continue();
    listen_to_stdin(true);
    show_prompt();
    while (!g.done) {
        Tcl_DoOneEvent(TCL_ALL_EVENTS);
        finish_output_line();
        drop_spent_cancellations(interp);  // an interrupted timer's, say: nothing evaluates here
    }
    listen_to_stdin(false);
    if (g_continued[0] >= 0) Tcl_DeleteFileHandler(g_continued[0]);
    plain_output();
    set_idle_interrupt_action(nullptr);
    return 0;
}

}  // namespace asna
