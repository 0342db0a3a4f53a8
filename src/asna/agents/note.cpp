#include "note.hpp"

#include <tcl.h>

#include <cstdarg>
#include <cstdio>
#include <string>

namespace asna {

void note(const char* fmt, ...) {
    va_list ap, again;
    va_start(ap, fmt);
    va_copy(again, ap);
    const int n = std::vsnprintf(nullptr, 0, fmt, ap);
    va_end(ap);
    std::string text(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
    if (n > 0) std::vsnprintf(text.data(), text.size() + 1, fmt, again);
    va_end(again);
    if (Tcl_Channel err = Tcl_GetStdChannel(TCL_STDERR)) {
        Tcl_WriteChars(err, text.data(), static_cast<int>(text.size()));
        Tcl_Flush(err);
    } else {
        std::fputs(text.c_str(), stderr);
    }
}

}  // namespace asna
