#pragma once
// The console's history: readline's list in memory, one file on disk kept across sessions.
// The file holds one entry a line, with backslash and newline written as \\ and \n, so a
// command typed over several lines comes back as one entry.
#include <cstddef>
#include <string>

namespace asna {

class History {
public:
    // An empty path keeps history for this session only.
    History(std::string path, std::size_t limit);

    // Reads the file into readline's list (the newest `limit` entries).
    void load();

    // Adds an entry unless it repeats the previous one, and appends it to the file (a file that
    // cannot be written is said once on stderr; the entries stay in memory).
    void add(const std::string& entry);

    // $ASNA_HISTORY if set (empty: no file), else ~/.asna_history, else no file.
    static std::string default_path();

    static std::string escape(const std::string& entry);
    static std::string unescape(const std::string& line);

private:
    void rewrite();

    std::string path_;
    std::size_t limit_;
    std::size_t lines_in_file_ = 0;
    bool told_ = false;  // that the file cannot be written
};

}  // namespace asna
