#include "asn/dispatcher/script.hpp"

#include <tcl.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include "appcom/log.hpp"
#include "appcom/text_file.hpp"
#include "asn/dispatcher/log_watch.hpp"
#include "asn/dispatcher/registry.hpp"

namespace asn::reg {

namespace {

// Where the next command starts: past blanks, empty commands and comment
// lines (a backslash before a newline continues a comment).
const char* command_start(const char* p, const char* end) {
  while (p < end) {
    if (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n' || *p == ';') {
      ++p;
    } else if (*p == '#') {
      while (p < end && *p != '\n') p += (*p == '\\' && p + 1 < end) ? 2 : 1;
    } else {
      break;
    }
  }
  return p;
}

}  // namespace

int run_script(const ScriptOptions& opt, appcom::Log& plog, std::FILE* err) {
  std::string text, why;
  if (!appcom::read_text_file(opt.file, text, why)) {
    std::fprintf(err, "asnr: cannot read script %s: %s\n", opt.file.c_str(), why.c_str());
    return 1;
  }
  // Lines end as Tcl's source reads them: CRLF and a lone CR are newlines, so a script
  // saved with CRLF line endings continues a line with a backslash and logs no CR. A UTF-8
  // byte-order mark before the first command is skipped, as source skips it.
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  std::string lf;
  lf.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') lf += text[i];
    else if (i + 1 == text.size() || text[i + 1] != '\n') lf += '\n';
  }
  text.swap(lf);
  std::string name = opt.name.empty() ? std::filesystem::path(opt.file).stem().string() : opt.name;

  Registry reg(name, nullptr, &plog);
  reg.stop_on(opt.stop);
  if (!reg.open_logs(opt.log_dir, why)) {
    std::fprintf(err, "asnr: %s\n", why.c_str());
    return 1;
  }
  // Logs that cannot be written (a full disk) are reported once each, and fail the run; one that
  // takes writes again goes on (and the run still fails: a part of it is missing).
  LogWatch watch;
  const std::vector<std::string> paths = reg.log_paths();
  watch.add(paths[0], reg, false, false);
  watch.add(paths[1], reg, true, false);
  bool logs_lost = false;
  // After a command that stepped, and every 256 others: a check flushes and stats both files,
  // too dear for each of a script's thousands of registrations.
  std::uint64_t checked_at_step = 0, unchecked = 0;
  auto check_logs = [&] {
    checked_at_step = reg.steps();
    unchecked = 0;
    for (const LogWatch::Finding& f : watch.check(reg.steps())) {
      std::fprintf(err, "asnr: %s\n", f.text.c_str());
      logs_lost = true;
    }
  };
  // Only for Tcl_ParseCommand's error messages; nothing is evaluated in it.
  Tcl_Interp* parser = Tcl_CreateInterp();
  int status = 0;
  const char* p = text.c_str();
  const char* end = p + text.size();
  // The line of a place in the text, counted on from the last place asked
  // about (places only move forward), so a long script is read in time
  // proportional to its length.
  const char* counted = p;
  int counted_line = 1;
  auto line_of = [&](const char* at) {
    counted_line += static_cast<int>(std::count(counted, at, '\n'));
    counted = at;
    return counted_line;
  };
  bool returned = false;
  // Answers that cannot be written (stdout on a full disk, a reader gone) are reported once,
  // and fail the run, as a log that cannot be written does; the run and its logs go on.
  bool answers_lost = false;
  while (p < end) {
    Tcl_Parse parse;
    int line = line_of(p);
    if (Tcl_ParseCommand(parser, p, static_cast<int>(end - p), 0, &parse) != TCL_OK) {
      // The command that cannot be parsed starts after blank lines and comments.
      line = line_of(command_start(p, end));
      // The rest of the file cannot be split into commands, --keep-going or not. Both logs
      // say so too, as they tell a message the registry could not evaluate: the run ends here.
      const std::string why = std::string(Tcl_GetStringResult(parser)) + ": the rest of the script cannot be "
                              "split into commands, and is not run";
      std::fprintf(err, "%s:%d: %s\n", opt.file.c_str(), line, why.c_str());
      const std::string logged = "line " + std::to_string(line) + ": " + why;
      reg.show("error: " + logged);
      reg.record("error", json_field("error", logged));
      status = 1;
      break;
    }
    if (parse.numWords > 0) {
      line = line_of(parse.commandStart);
      std::string cmd(parse.commandStart, parse.commandSize);
      while (!cmd.empty() && (cmd.back() == '\n' || cmd.back() == ';' || cmd.back() == ' ' ||
                              cmd.back() == '\t' || cmd.back() == '\r')) {
        cmd.pop_back();
      }
      Outcome out = reg.evaluate(Caller{}, cmd);
      // A `return` at the top level ends the script, as it ends a file Tcl's source reads.
      returned = out.ok && out.returned;
      // What a command answers (ASNR-get's value, ASNR-show-network's
      // listing, the step ASNR-spread-for reached) is the script's output;
      // the bare acknowledgement of a command that only acts is not.
      if (out.ok && !out.text.empty() && out.text != "ok") {
        std::printf("%s\n", out.text.c_str());
        // Whoever reads it sees each answer as it comes.
        if (std::fflush(stdout) != 0 && !answers_lost) {
          std::fprintf(err, "asnr: cannot write the script's answers to stdout: %s; from line %d on they are "
                       "lost (the logs hold the run)\n", std::strerror(errno), line);
          answers_lost = true;
        }
      }
      if (!out.ok) {
        // A command failing inside a loop's body is on a line of its own.
        if (out.line > 1) line += out.line - 1;
        std::fprintf(err, "%s:%d: %s\n", opt.file.c_str(), line, out.text.c_str());
        status = 1;
      }
    }
    p = parse.commandStart + parse.commandSize;
    Tcl_FreeParse(&parse);
    if (reg.steps() != checked_at_step || ++unchecked == 256) check_logs();
    if (reg.stopping()) {
      std::fprintf(err, "%s:%d: stopped by a signal at step %llu; the logs hold the run until then\n",
                   opt.file.c_str(), line, static_cast<unsigned long long>(reg.steps()));
      status = 1;
      break;
    }
    if (returned || (status != 0 && !opt.keep_going)) break;
  }
  Tcl_DeleteInterp(parser);
  check_logs();
  return logs_lost || answers_lost ? 1 : status;
}

}  // namespace asn::reg
