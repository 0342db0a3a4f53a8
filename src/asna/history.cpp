// History entries in readline's list, mirrored to a file: each entry is appended as soon as it
// is added, so a killed asna loses nothing; the file is rewritten when it grows past the limit.
#include "history.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <unistd.h>
#include <vector>

#include <readline/history.h>

namespace asna {
namespace {

// Commands may hold secrets: a new history file is readable by its owner only.
void create_private(const std::string& path) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0600);
    if (fd >= 0) ::close(fd);
}

}  // namespace

History::History(std::string path, std::size_t limit) : path_(std::move(path)), limit_(limit) {
    stifle_history(static_cast<int>(limit_));
}

std::string History::default_path() {
    if (const char* path = std::getenv("ASNA_HISTORY")) return path;
    if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
        return std::string(home) + "/.asna_history";
    }
    return {};
}

std::string History::escape(const std::string& entry) {
    std::string out;
    for (char c : entry) {
        if (c == '\\') {
            out += "\\\\";
        } else if (c == '\n') {
            out += "\\n";
        } else {
            out += c;
        }
    }
    return out;
}

std::string History::unescape(const std::string& line) {
    std::string out;
    for (std::size_t i = 0; i < line.size(); ++i) {
        if (line[i] == '\\' && i + 1 < line.size() && (line[i + 1] == '\\' || line[i + 1] == 'n')) {
            out += line[i + 1] == 'n' ? '\n' : '\\';
            ++i;
        } else {
            out += line[i];
        }
    }
    return out;
}

void History::load() {
    if (path_.empty()) return;
    std::ifstream in(path_);
    std::vector<std::string> entries;
    for (std::string line; std::getline(in, line);) {
        if (!line.empty()) entries.push_back(unescape(line));
    }
    const std::size_t first = entries.size() > limit_ ? entries.size() - limit_ : 0;
    for (std::size_t i = first; i < entries.size(); ++i) add_history(entries[i].c_str());
    lines_in_file_ = entries.size();
    if (lines_in_file_ > limit_) rewrite();
    using_history();
}

void History::add(const std::string& entry) {
    HIST_ENTRY* last = history_length > 0 ? history_get(history_base + history_length - 1) : nullptr;
    if (last != nullptr && entry == last->line) return;
    add_history(entry.c_str());
    using_history();
    if (path_.empty()) return;
    create_private(path_);
    errno = 0;
    std::ofstream out(path_, std::ios::app);
    out << escape(entry) << '\n';
    out.flush();
    if (!out) {
        // Said once, before the command runs (the prompt is not on the screen): the user would
        // otherwise find the history gone only in the next session.
        if (!told_) {
            std::fprintf(stderr, "asna: cannot write the history file %s%s%s; this session's history is kept "
                         "in memory only\n", path_.c_str(), errno != 0 ? ": " : "", errno != 0 ? std::strerror(errno) : "");
            told_ = true;
        }
        return;
    }
    if (++lines_in_file_ > limit_) {
        out.close();
        rewrite();
    }
}

// Writes readline's list (already cut to the limit) to a new file that replaces the old one.
void History::rewrite() {
    const std::string temporary = path_ + ".new";
    ::unlink(temporary.c_str());
    create_private(temporary);
    {
        std::ofstream out(temporary, std::ios::trunc);
        for (int i = 0; i < history_length; ++i) {
            if (HIST_ENTRY* e = history_get(history_base + i)) out << escape(e->line) << '\n';
        }
        if (!out) return;
    }
    if (std::rename(temporary.c_str(), path_.c_str()) == 0) lines_in_file_ = history_length;
}

}  // namespace asna
