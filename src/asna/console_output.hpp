#pragma once
// Output that Tcl writes while readline shows the prompt (a timer's puts, a skill's body, a
// background error) would land in the middle of the line being typed. A Tcl channel stacked
// on stdout and stderr takes that line off the screen before the output and draws it again
// after, as it was, the cursor where it was.
#include <tcl.h>

namespace asna {

// Stacks the redrawing layer; prompt_shown() says whether readline has the prompt on screen.
void redraw_around_output(bool (*prompt_shown)());
// Takes the layer off again (the console is closing).
void plain_output();

}  // namespace asna
