// The subcommands of asn-log, one file each. Each takes the words after
// its name and returns the exit status; usage errors are thrown as
// UsageError, other failures as Failure (cli.hpp).
#pragma once

#include <string>
#include <vector>

namespace asn::logtool {

using Words = std::vector<std::string>;

int cmd_summary(const Words& args);
int cmd_steps(const Words& args);
int cmd_flows(const Words& args);
int cmd_plot(const Words& args);
int cmd_graph(const Words& args);
int cmd_diff(const Words& args);

// Exit status of a command that finished its job: 1 when some lines of the
// run could not be read, else 0.
inline int finish(unsigned long long bad_lines) { return bad_lines ? 1 : 0; }

}  // namespace asn::logtool
