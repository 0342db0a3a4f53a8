#include "console_output.hpp"

#include <cerrno>
#include <cstdio>

#include <readline/readline.h>

namespace asna {
namespace {

bool (*g_prompt_shown)() = nullptr;

struct Layer {
    Tcl_Channel self = nullptr;  // the stacked channel; what it writes to is below it
};
Layer* g_layers[2] = {nullptr, nullptr};

Tcl_Channel below(ClientData data) { return Tcl_GetStackedChannel(static_cast<Layer*>(data)->self); }

// The line taken off the screen for output that has not ended its last line yet: Tcl writes
// a long puts in pieces of its buffer's size, and a piece may end in the middle of a line.
// Drawing the prompt there put it after that line's start, and taking it off again for the
// next piece erased that start with it.
Tcl_Channel g_unfinished = nullptr;  // the channel whose output ended mid-line, while off

void draw_line_again() {
    rl_on_new_line();
    rl_redisplay();
}

int output(ClientData data, const char* buf, int size, int* error) {
    if (g_prompt_shown == nullptr || !g_prompt_shown()) {
        const int n = Tcl_WriteRaw(below(data), buf, size);
        if (n < 0) *error = Tcl_GetErrno();
        return n;
    }
    const bool was_off = g_unfinished != nullptr;
    if (!was_off) {
        rl_clear_visible_line();
        std::fflush(rl_outstream);  // readline's own writes are buffered; this one is not
    }
    const int n = Tcl_WriteRaw(below(data), buf, size);
    if (n < 0) *error = Tcl_GetErrno();
    if (n > 0 ? buf[n - 1] != '\n' : was_off) {
        g_unfinished = below(data);
    } else {
        g_unfinished = nullptr;
        draw_line_again();
    }
    return n;
}

int input(ClientData data, char* buf, int size, int* error) {
    const int n = Tcl_ReadRaw(below(data), buf, size);
    if (n < 0) *error = Tcl_GetErrno();
    return n;
}

int close2(ClientData data, Tcl_Interp*, int flags) {
    if ((flags & (TCL_CLOSE_READ | TCL_CLOSE_WRITE)) != 0) return EINVAL;  // only a whole close
    for (Layer*& l : g_layers)
        if (l == data) l = nullptr;
    delete static_cast<Layer*>(data);
    return 0;
}

void watch(ClientData data, int mask) {
    const Tcl_Channel parent = below(data);
    Tcl_ChannelWatchProc(Tcl_GetChannelType(parent))(Tcl_GetChannelInstanceData(parent), mask);
}

int handle(ClientData data, int direction, ClientData* out) {
    return Tcl_GetChannelHandle(below(data), direction, out);
}

int block_mode(ClientData, int) { return 0; }

int handler(ClientData, int mask) { return mask; }

Tcl_ChannelType g_type = {
    "asna-console", TCL_CHANNEL_VERSION_5, TCL_CLOSE2PROC, input, output, nullptr, nullptr, nullptr,
    watch, handle, close2, block_mode, nullptr, handler, nullptr, nullptr, nullptr,
};

}  // namespace

void redraw_around_output(bool (*prompt_shown)()) {
    g_prompt_shown = prompt_shown;
    const int kinds[2] = {TCL_STDOUT, TCL_STDERR};
    for (int i = 0; i < 2; ++i) {
        Tcl_Channel ch = Tcl_GetStdChannel(kinds[i]);
        if (ch == nullptr || g_layers[i] != nullptr) continue;
        auto* l = new Layer;
        l->self = Tcl_StackChannel(nullptr, &g_type, l, TCL_WRITABLE, ch);
        if (l->self == nullptr) {
            delete l;
            continue;
        }
        g_layers[i] = l;
    }
}

void finish_output_line() {
    if (g_unfinished == nullptr) return;
    const Tcl_Channel chan = g_unfinished;
    g_unfinished = nullptr;
    if (g_prompt_shown == nullptr || !g_prompt_shown()) return;
    Tcl_WriteRaw(chan, "\n", 1);
    draw_line_again();
}

void plain_output() {
    g_unfinished = nullptr;
    for (Layer* l : g_layers) {
        if (l != nullptr) Tcl_UnstackChannel(nullptr, l->self);  // close2 forgets it
    }
    g_prompt_shown = nullptr;
}

}  // namespace asna
