#pragma once
// Output that Tcl writes while readline shows the prompt (a timer's puts, a skill's body, a
// background error) would land in the middle of the line being typed. A Tcl channel stacked
// on stdout and stderr takes that line off the screen before the output and draws it again
// after, as it was, the cursor where it was. Output that ends in the middle of a line (a long
// puts, written in pieces, or puts -nonewline) keeps the line off until it ends its line, or
// until the event that wrote it is done: then the console ends that line on the screen, and
// draws the prompt on the next.
#include <tcl.h>

namespace asna {

// Stacks the redrawing layer; prompt_shown() says whether readline has the prompt on screen.
void redraw_around_output(bool (*prompt_shown)());
// Ends a line that output left unfinished while the prompt was off, and draws it again;
// called once the event that wrote it is served, and before a key is read.
void finish_output_line();
// Takes the layer off again (the console is closing).
void plain_output();

}  // namespace asna
