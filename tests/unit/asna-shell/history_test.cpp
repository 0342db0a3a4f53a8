// The history file: format, duplicates, the limit, reading it back.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <readline/history.h>
#include <stdlib.h>

#include <catch2/catch.hpp>

#include "history.hpp"

using Lines = std::vector<std::string>;

namespace {

struct TempFile {
    std::string dir;
    std::string path;
    TempFile() {
        std::string pattern = (std::filesystem::temp_directory_path() / "asna-hist-XXXXXX").string();
        REQUIRE(mkdtemp(pattern.data()) != nullptr);
        dir = pattern;
        path = dir + "/history";
        clear_history();
    }
    ~TempFile() {
        std::error_code ignored;
        std::filesystem::remove_all(dir, ignored);
        clear_history();
    }
    Lines lines() const {
        std::ifstream in(path);
        Lines out;
        for (std::string line; std::getline(in, line);) out.push_back(line);
        return out;
    }
};

Lines in_memory() {
    Lines out;
    for (int i = 0; i < history_length; ++i) out.push_back(history_get(history_base + i)->line);
    return out;
}

}  // namespace

TEST_CASE("escape and unescape keep backslashes and newlines apart") {
    const std::string entry = "proc p {} {\n  puts \"a\\nb\\\\\"\n}";
    const std::string line = asna::History::escape(entry);
    CHECK(line.find('\n') == std::string::npos);
    CHECK(line == "proc p {} {\\n  puts \"a\\\\nb\\\\\\\\\"\\n}");
    CHECK(asna::History::unescape(line) == entry);
    CHECK(asna::History::unescape("a\\tb\\") == "a\\tb\\");  // other escapes stay as they are
}

TEST_CASE("entries are appended at once, repeats skipped, the file kept to the limit") {
    TempFile f;
    asna::History h(f.path, 3);
    h.add("one");
    h.add("one");
    h.add("two\nlines");
    h.add("x\\y");
    CHECK(f.lines() == Lines{"one", "two\\nlines", "x\\\\y"});
    CHECK((std::filesystem::status(f.path).permissions() & std::filesystem::perms::all) ==
          (std::filesystem::perms::owner_read | std::filesystem::perms::owner_write));
    h.add("four");
    CHECK(f.lines() == Lines{"two\\nlines", "x\\\\y", "four"});
    CHECK(in_memory() == Lines{"two\nlines", "x\\y", "four"});
}

TEST_CASE("load reads the newest entries back whole and cuts an overlong file") {
    TempFile f;
    std::ofstream(f.path) << "a\nb\\nc\nd\ne\n";
    asna::History h(f.path, 3);
    h.load();
    CHECK(in_memory() == Lines{"b\nc", "d", "e"});
    CHECK(f.lines() == Lines{"b\\nc", "d", "e"});
    h.add("e");  // same as the last entry read
    CHECK(f.lines().size() == 3);
}

TEST_CASE("the history file comes from ASNA_HISTORY, else HOME") {
    setenv("ASNA_HISTORY", "/some/where", 1);
    CHECK(asna::History::default_path() == "/some/where");
    setenv("ASNA_HISTORY", "", 1);
    CHECK(asna::History::default_path().empty());
    unsetenv("ASNA_HISTORY");
    setenv("HOME", "/home/dude", 1);
    CHECK(asna::History::default_path() == "/home/dude/.asna_history");
    unsetenv("HOME");
    CHECK(asna::History::default_path().empty());
}

TEST_CASE("an empty path keeps history in memory only") {
    clear_history();
    asna::History h("", 10);
    h.load();
    h.add("only here");
    CHECK(in_memory() == Lines{"only here"});
    clear_history();
}
