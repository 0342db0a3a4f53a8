#pragma once
// Extra words for the console's tab completion (agent handles, proposition names, ...).
// C++ code adds a source; Tcl code appends words to the list variable ::asna::completions.
// Words are offered in every position of a command line; command names only where a command
// starts. Sources are called on the main thread, each time the user presses Tab.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <tcl.h>

namespace asna {

class Completion {
public:
    using Source = std::function<std::vector<std::string>()>;

    // Adds a source of words; it lives as long as the process.
    static void add_source(Source source);

    // Every source's words, in the order the sources were added.
    static std::vector<std::string> extra_words();
};

// The Tcl list variable whose words are offered too.
inline constexpr const char* kCompletionVariable = "::asna::completions";

// What the console offers for `word`, the word being completed; `before` is the text of the
// line in front of it. Files means: fall back to file-name completion.
struct Candidates {
    std::vector<std::string> words;  // sorted, unique, all starting with word
    bool files = false;
};
Candidates complete_word(Tcl_Interp* interp, std::string_view before, std::string_view word);

}  // namespace asna
