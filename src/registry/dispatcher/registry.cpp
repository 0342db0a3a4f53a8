#include "asn/dispatcher/registry.hpp"
#include "asn/dispatcher/pv_list.hpp"

#include <fcntl.h>
#include <stdio_ext.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/file.h>
#include <tcl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "appcom/log.hpp"
#include "asn/logs/json.hpp"
#include "commands.hpp"
#include "safe_interp.hpp"

namespace asn::reg {

std::string json_field(std::string_view key, std::string_view value) {
  std::string out = ",";
  asn::logs::append_json_string(out, key);
  out += ':';
  asn::logs::append_json_string(out, value);
  return out;
}

Registry::Registry(std::string name, Outbox* outbox, appcom::Log* plog)
    : name_(std::move(name)), outbox_(outbox), plog_(plog) {
  static const bool tcl_ready = (Tcl_FindExecutable(nullptr), true);
  (void)tcl_ready;
  master_ = Tcl_CreateInterp();
  net_.set_threads(tunables_.threads);
}

Registry::~Registry() {
  set_logging(Logging::off);
  Tcl_DeleteInterp(master_);
  // A log that failed ends with its last whole line.
  if (text_fault_.failed) cut_failed_log(false);
  if (jsonl_fault_.failed) cut_failed_log(true);
  if (text_file_) std::fclose(text_file_);
  if (jsonl_file_) std::fclose(jsonl_file_);
}

// Opens one log file for writing (truncated); in a server, with its own
// 64 KiB buffer.
namespace {

// Whether another process holds the lock a registry keeps on its trace. Two
// registries of one name writing one folder (one spawned in place of another
// that hung and then woke up, or one started by hand beside it) would write
// into, rename and truncate each other's logs.
bool locked_by_another(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool taken = flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return taken;
}

// Held while a registry looks for another of its name and opens its logs, by every registry
// writing that folder: the look and the open are one step, so two started at the same instant
// cannot both find the logs free (both then wrote, renamed and truncated the same files). It
// lasts milliseconds; the lock on the trace itself is what lasts the run.
class FolderLock {
 public:
  explicit FolderLock(const std::string& dir) : fd_(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
    if (fd_ >= 0)
      while (flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
      }
  }
  ~FolderLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_;
};

// Whether path is the file f has open: the trace this registry holds the lock on itself.
bool is_open_as(const std::string& path, std::FILE* f) {
  struct stat at {}, open {};
  return f && ::stat(path.c_str(), &at) == 0 && fstat(fileno(f), &open) == 0 && at.st_dev == open.st_dev &&
         at.st_ino == open.st_ino;
}

bool ends_with(const std::string& s, std::string_view end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

std::FILE* Registry::open_log_file(const std::string& path, std::vector<char>& buf) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  // Held while the file is open (and let go when the process dies, even by SIGKILL).
  if (f && ends_with(path, ".jsonl")) flock(fileno(f), LOCK_EX | LOCK_NB);
  if (f && !script_mode()) {
    // The server flushes before every message it sends and at the end of
    // every turn of its loop (flush_logs), so whoever hears from the
    // registry can read everything logged before it, and nothing waits in
    // the buffer while the registry sleeps, at one write(2) per flush
    // instead of one per line.
    buf.resize(1 << 16);
    std::setvbuf(f, buf.data(), _IOFBF, buf.size());
  }
  return f;
}

namespace {

bool holds_something(const std::string& path) {
  std::error_code ec;
  return std::filesystem::file_size(path, ec) > 0 && !ec;
}

// A log whose registry was killed between two writes of one turn (a turn
// that logs more than the 64 KiB buffer) ends in the middle of a line.
bool ends_mid_line(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat st {};
  char last = '\n';
  if (fstat(fd, &st) == 0 && st.st_size > 0 && ::pread(fd, &last, 1, st.st_size - 1) != 1) last = '\n';
  ::close(fd);
  return last != '\n';
}

}  // namespace

std::string Registry::keep_earlier_logs() {
  const std::string log = log_base_ + ".log", jsonl = log_base_ + ".jsonl";
  if (!holds_something(log) && !holds_something(jsonl)) return {};
  std::error_code ec;
  for (unsigned n = 1; n < 100000; ++n) {
    const std::string suffix = "." + std::to_string(n);
    if (std::filesystem::exists(log + suffix, ec) || std::filesystem::exists(jsonl + suffix, ec)) continue;
    std::string kept, cut;
    for (const std::string& path : {log, jsonl}) {
      if (!std::filesystem::exists(path, ec)) continue;
      std::filesystem::rename(path, path + suffix, ec);
      if (ec) return "cannot keep the earlier run's log " + path + " (" + ec.message() + "): it is overwritten";
      kept += (kept.empty() ? "" : " and ") + path + suffix;
      if (ends_mid_line(path + suffix)) cut += (cut.empty() ? "" : " and ") + path + suffix;
    }
    if (!cut.empty()) {
      cut = "; the last line of " + cut + " is cut short: that registry was stopped while writing it (asn-log "
            "reports the line as a truncated record)";
    }
    return "an earlier run of registry " + name_ + " left its logs here: kept as " + kept + cut;
  }
  return "an earlier run of registry " + name_ + " left its logs here, and " + log + ".1 to .99999 are taken: "
         "they are overwritten";
}

bool Registry::open_logs(const std::string& dir, std::string& err) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    err = "cannot create log directory " + dir + ": " + ec.message();
    return false;
  }
  log_base_ = (std::filesystem::path(dir) / name_).string();
  const FolderLock folder(dir);
  logs_taken_ = locked_by_another(log_base_ + ".jsonl");
  if (logs_taken_) {
    err = "another registry " + name_ + " is running and writing its logs in " + dir +
          " (" + log_base_ + ".jsonl): two must not share them";
    return false;
  }
  // A script is an experiment run again and again: its logs are its output,
  // overwritten. A served registry may follow one that crashed: keep its logs.
  if (!script_mode()) {
    const std::string kept = keep_earlier_logs();
    if (!kept.empty() && plog_) plog_->info(kept);
  }
  text_fault_ = jsonl_fault_ = WriteFault{};
  text_file_ = open_log_file(log_base_ + ".log", text_buf_);
  jsonl_file_ = text_file_ ? open_log_file(log_base_ + ".jsonl", jsonl_buf_) : nullptr;
  if (!text_file_ || !jsonl_file_) {
    // Why it failed (a folder it may not write in, a folder in the file's place) is the user's
    // first question.
    err = "cannot open " + log_base_ + (text_file_ ? ".jsonl" : ".log") + " for writing: " + std::strerror(errno);
    return false;
  }
  text_ = std::make_unique<asn::logs::TextLog>(text_file_);
  jsonl_ = std::make_unique<asn::logs::JsonlLog>(jsonl_file_);
  jsonl_sink_ = std::make_unique<asn::logs::Sink>(jsonl_file_);
  if (!script_mode()) {
    text_->flush_each_line(false);
    jsonl_->flush_each_line(false);
    jsonl_sink_->flush_each_line(false);
  }
  set_flow_limit(tunables_.log_flow_limit);
  set_logging(tunables_.logging);
  return true;
}

std::vector<std::string> Registry::log_paths() const {
  if (log_base_.empty()) return {};
  // The folder made normal, not the name: a script's NAME . or .. is the start of its logs'
  // names (..log, ...jsonl), not a step up.
  std::error_code ec;
  const std::filesystem::path whole = std::filesystem::absolute(log_base_, ec);
  std::string base = (whole.parent_path().lexically_normal() / whole.filename()).string();
  if (ec) base = log_base_;
  return {base + ".log", base + ".jsonl"};
}

std::FILE* Registry::reopen_log(bool jsonl, std::string& why) {
  const std::string path = log_base_ + (jsonl ? ".jsonl" : ".log");
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  const FolderLock folder(std::filesystem::path(path).parent_path().string());
  // The lock on a trace still in place is this registry's own (only the text log went).
  if (!is_open_as(log_base_ + ".jsonl", jsonl_file_) && locked_by_another(log_base_ + ".jsonl")) {
    why = "another registry " + name_ + " writes it now (this one was replaced)";
    return nullptr;
  }
  std::vector<char> buf;
  std::FILE* f = ec ? nullptr : open_log_file(path, buf);
  if (!f) {
    why = ec ? ec.message() : std::strerror(errno);
    return nullptr;
  }
  // A log that failed ends with its last whole line, renamed (rotated) too.
  if ((jsonl ? jsonl_fault_ : text_fault_).failed) cut_failed_log(jsonl);
  // Swap the writer while it is detached from the network.
  const Logging was = attached_;
  set_logging(Logging::off);
  const std::string header = "the log file was removed or renamed while the registry ran; this one begins at step " +
                             std::to_string(net_.steps()) + " with the network as it is now";
  // The new file and its buffer in place of the old ones (closed first: the
  // old buffer serves the old file to its end).
  auto take = [&](std::FILE*& file, std::vector<char>& file_buf) {
    std::fclose(file);
    file = f;
    file_buf.swap(buf);
  };
  if (jsonl) {
    take(jsonl_file_, jsonl_buf_);
    jsonl_ = std::make_unique<asn::logs::JsonlLog>(jsonl_file_);
    jsonl_sink_ = std::make_unique<asn::logs::Sink>(jsonl_file_);
    jsonl_->flush_each_line(false);
    jsonl_sink_->flush_each_line(false);
  } else {
    take(text_file_, text_buf_);
    text_ = std::make_unique<asn::logs::TextLog>(text_file_);
    text_->flush_each_line(false);
  }
  // The new file holds the run from this step: a write that fails at once loses what follows it.
  (jsonl ? jsonl_fault_ : text_fault_) = WriteFault{};
  (jsonl ? jsonl_fault_ : text_fault_).whole = net_.steps();
  begin_anew(jsonl, header);
  set_flow_limit(tunables_.log_flow_limit);
  set_logging(was);
  flush_logs();
  return f;
}

void Registry::flush_logs() {
  errno = 0;
  // What a failed log's buffer holds would follow its cut line: dropped.
  for (bool jsonl : {false, true}) {
    std::FILE* f = jsonl ? jsonl_file_ : text_file_;
    if (f && (jsonl ? jsonl_fault_ : text_fault_).failed) __fpurge(f);
    else if (f) std::fflush(f);
  }
  watch_writes();
}

void Registry::watch_writes() {
  for (bool jsonl : {false, true}) {
    std::FILE* f = jsonl ? jsonl_file_ : text_file_;
    WriteFault& w = jsonl ? jsonl_fault_ : text_fault_;
    if (!f || w.failed) continue;
    if (!std::ferror(f)) {
      w.whole = net_.steps();
      continue;
    }
    w.failed = true;
    struct stat st {};
    w.size = fstat(fileno(f), &st) == 0 ? st.st_size : 0;
    // A write that failed earlier (a full buffer's) may have left no errno: one byte past what
    // the file holds (cut off again later) finds out why.
    w.err = errno;
    if (w.err == 0 && ::write(fileno(f), "\n", 1) != 1) w.err = errno;
    if (w.err == 0) w.err = EIO;
  }
}

namespace {

// Where the last whole line of the file f has open ends, at or before `size`
// (0 if it holds none); -1 if it cannot be read. Read through the descriptor,
// not the log's path: the file may have been renamed (rotated) meanwhile.
off_t last_line_end(std::FILE* f, off_t size) {
  const std::string self = "/proc/self/fd/" + std::to_string(fileno(f));
  const int fd = ::open(self.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return -1;
  char buf[4096];
  off_t end = size, found = 0;
  while (end > 0 && found == 0) {
    const off_t from = end > static_cast<off_t>(sizeof buf) ? end - static_cast<off_t>(sizeof buf) : 0;
    const ssize_t n = ::pread(fd, buf, static_cast<std::size_t>(end - from), from);
    if (n <= 0) break;
    for (ssize_t i = n; i-- > 0 && found == 0;) {
      if (buf[i] == '\n') found = from + i + 1;
    }
    end = from;
  }
  ::close(fd);
  return found;
}

}  // namespace

bool Registry::cut_failed_log(bool jsonl) {
  std::FILE* f = jsonl ? jsonl_file_ : text_file_;
  WriteFault& w = jsonl ? jsonl_fault_ : text_fault_;
  const off_t keep = last_line_end(f, w.size);
  __fpurge(f);
  if (keep < 0 || ::ftruncate(fileno(f), keep) != 0 || fseeko(f, keep, SEEK_SET) != 0) return false;
  w.size = keep;
  return true;
}

bool Registry::resume_log(bool jsonl) {
  std::FILE* f = jsonl ? jsonl_file_ : text_file_;
  WriteFault& w = jsonl ? jsonl_fault_ : text_fault_;
  // Not while its disk is still full (each try would write the network again).
  struct statvfs disk {};
  if (!f || !w.failed || (fstatvfs(fileno(f), &disk) == 0 && disk.f_bavail == 0)) return false;
  if (!cut_failed_log(jsonl)) return false;
  std::clearerr(f);
  const bool attached = jsonl ? attached_ != Logging::off : attached_ == Logging::all;
  if (attached) {
    begin_anew(jsonl, "the log could not be written after step " + std::to_string(w.whole) + " (" +
                          std::strerror(w.err) + "); it goes on at step " + std::to_string(net_.steps()) +
                          " with the network as it is now");
  }
  if (std::fflush(f) != 0 || std::ferror(f)) {
    cut_failed_log(jsonl);  // still full: as it was
    return false;
  }
  w = WriteFault{};
  w.whole = net_.steps();
  return true;
}

void Registry::set_logging(Logging l) {
  bool text_was = attached_ == Logging::all, jsonl_was = attached_ != Logging::off;
  bool text_now = text_ && l == Logging::all, jsonl_now = jsonl_ && l != Logging::off;
  if (text_was && !text_now) net_.remove_observer(text_.get());
  if (!text_was && text_now) net_.add_observer(text_.get());
  if (jsonl_was && !jsonl_now) net_.remove_observer(jsonl_.get());
  if (!jsonl_was && jsonl_now) net_.add_observer(jsonl_.get());
  attached_ = !jsonl_now ? Logging::off : text_now ? Logging::all : Logging::jsonl;
}

void Registry::begin_anew(bool jsonl, const std::string& header) {
  if (jsonl) {
    std::string line = "{\"type\":\"reopened\",\"step\":";
    asn::logs::append_uint(line, net_.steps());
    line += ",\"threshold\":";
    asn::logs::append_json_number(line, net_.threshold());
    line += json_field("note", header) + "}\n";
    jsonl_sink_->lines(line);
    net_.replay(*jsonl_);
  } else {
    text_->reopened(header, net_.threshold());
    net_.replay(*text_);
  }
}

void Registry::switch_logging(Logging l) {
  const bool text_was = attached_ == Logging::all, jsonl_was = attached_ != Logging::off;
  set_logging(l);
  const std::string header = "logging was switched off and on again; this log goes on at step " +
                             std::to_string(net_.steps()) + " with the network as it is now";
  if (!jsonl_was && attached_ != Logging::off) begin_anew(true, header);
  if (!text_was && attached_ == Logging::all) begin_anew(false, header);
}

void Registry::set_flow_limit(std::uint64_t limit) {
  if (text_) text_->set_flow_limit(limit);
  if (jsonl_) jsonl_->set_flow_limit(limit);
}

void Registry::note(const std::string& text) {
  if (attached_ == Logging::all) text_->note(text);
  if (plog_) plog_->info(name_ + ": " + text);
}

void Registry::show(const std::string& text) {
  if (attached_ == Logging::all) text_->note(text);
}

void Registry::record(std::string_view type, const std::string& fields) {
  if (attached_ == Logging::off) return;
  std::string& line = record_;
  line = "{\"type\":";
  asn::logs::append_json_string(line, type);
  line += ",\"step\":";
  asn::logs::append_uint(line, net_.steps());
  line += fields;
  line += "}\n";
  jsonl_sink_->lines(line);
}

Tcl_Interp* Registry::role_interp(Role r) {
  auto it = interps_.find(r);
  if (it != interps_.end()) return it->second;
  std::string name(to_string(r));
  Tcl_Interp* child = make_safe_interp(master_, name.c_str());
  add_role_commands(child, r, this);
  interps_[r] = child;
  return child;
}

Outcome Registry::evaluate(const Caller& caller, std::string_view script) {
  Outcome out;
  // Tcl would cut a name at a NUL byte, and the trace must stay JSON: such
  // a message is refused before it is evaluated or logged.
  if (std::string bad; !check_text(script, bad)) {
    out.ok = false;
    out.text = "the message " + bad + ": the registry takes UTF-8 text only";
    if (plog_ && !script_mode()) plog_->info(name_ + ": error: " + out.text);
    if (!run_ended_ && caller.role != Role::daemon && attached_ == Logging::all) text_->note("error: " + out.text);
    // The trace tells it too, without the text it cannot hold.
    if (!run_ended_ && caller.role != Role::daemon) record("error", json_field("error", out.text));
    return out;
  }
  if (run_ended_ && caller.role == Role::newcomer) begin_run();
  caller_ = caller;
  reply_step_ = 0;
  std::string text(script);
  // asnd's questions on the daemon channel (ASNR-info) are not part of the
  // dude's run: they stay out of its logs, which then depend on the run alone.
  const bool in_run = caller.role != Role::daemon;
  if (in_run && attached_ == Logging::all) text_->command(text);
  if (in_run && attached_ != Logging::off) jsonl_->command(net_, text);
  evaluating_ = text;
  failed_line_ = 0;
  out.ok = eval_bounded(role_interp(caller.role), text, tunables_.eval_time_limit, out.text,
                        caller.role == Role::script, caller.role == Role::script ? &out.returned : nullptr);
  evaluating_ = {};
  if (!out.ok) {
    out.line = failed_line_;
    // Tcl's own words name a command it does not have whole: one of a megabyte
    // made an answer larger than a frame.
    static constexpr std::string_view kInvalid = "invalid command name \"";
    if (out.text.size() > kInvalid.size() + kMaxNameLength + 1 && out.text.rfind(kInvalid, 0) == 0 &&
        out.text.back() == '"') {
      const std::string_view word(out.text.data() + kInvalid.size(), out.text.size() - kInvalid.size() - 1);
      out.text = std::string(kInvalid) + named(word) + "\"";
    }
    // Tcl's own words ("missing close-brace") do not say it was the message as a whole.
    if (!Tcl_CommandComplete(text.c_str())) out.text += " (the message is not a complete Tcl command)";
    if (out.text.rfind("invalid command name", 0) == 0) {
      const auto gone = caller.role == Role::newcomer ? gone_tags_.find({caller.peer, caller.tag}) : gone_tags_.end();
      out.text += caller.role == Role::newcomer
                      ? " (" + (gone != gone_tags_.end() ? "this tag's agent, " + gone->second.what + "; " : "") +
                            "the first message from a new agent must be ASNR-register-sensor, "
                            "ASNR-register-goal, ASNR-register-skill or "
                            "ASNR-register-unregistered-agent)"
                  : caller.role == Role::script
                      ? " (not a registry-side command)"
                  : out.text.rfind("invalid command name \"ASNR-register-", 0) == 0
                      ? " (this tag is registered already, as a " + std::string(to_string(caller.role)) +
                            " agent: each agent registers once, under a tag of its own)"
                      : " (not available to a " + std::string(to_string(caller.role)) +
                            " agent)";
    }
    if (in_run && attached_ == Logging::all) text_->note("error: " + out.text);
    if (plog_ && !script_mode()) plog_->info(name_ + ": error: " + out.text);
    if (in_run) record("error", json_field("command", text) + json_field("error", out.text));
  } else {
    out.reply_at_step = reply_step_;
  }
  caller_ = Caller{};
  return out;
}

void Registry::command_failed(Tcl_Interp* interp) {
  if (failed_line_ == 0) failed_line_ = running_line(interp, evaluating_);
}

Agent* Registry::agent(std::uint64_t id) {
  auto it = agents_.find(id);
  return it == agents_.end() ? nullptr : &it->second;
}

Agent* Registry::agent_at(std::uint64_t peer, std::uint32_t tag) {
  auto it = by_tag_.find({peer, tag});
  return it == by_tag_.end() ? nullptr : agent(it->second);
}

Agent* Registry::agent_named(Role role, std::string_view name) {
  if (role == Role::skill || role == Role::sensor) {
    auto& index = role == Role::skill ? skills_ : sensors_;
    auto it = index.find(name);
    return it == index.end() ? nullptr : agent(it->second);
  }
  for (auto& [id, a] : agents_) {
    if (a.role == role && a.name == name) return &a;
  }
  return nullptr;
}

std::vector<Agent*> Registry::goal_agents(std::string_view p, std::string_view v) {
  std::vector<Agent*> out;
  for (auto& [id, a] : agents_) {
    if (a.role == Role::goal && a.name == p && a.value == v) out.push_back(&a);
  }
  return out;
}

void Registry::release_goal(const Agent& holder) {
  if (holder.role != Role::goal || holder.value.empty()) return;
  for (const Agent* a : goal_agents(holder.name, holder.value)) {
    if (a != &holder) return;  // another agent still holds it
  }
  net_.remove_goal(holder.name, holder.value);
}

std::vector<const Agent*> Registry::agents_in_order() const {
  std::vector<const Agent*> out;
  out.reserve(agents_.size());
  for (const auto& [id, a] : agents_) out.push_back(&a);
  return out;
}

bool Registry::has_agents_on(std::uint64_t peer) const { return agents_on_peer_.count(peer) != 0; }

void Registry::add_agent(const Caller& caller, Role role, std::string name, std::string value) {
  if (caller.role != Role::newcomer) return;  // a declaration: no channel, no agent
  const std::uint64_t id = next_agent_++;
  Agent& a = agents_[id];
  a.id = id;
  a.role = role;
  a.name = std::move(name);
  a.value = std::move(value);
  a.peer = caller.peer;
  a.tag = caller.tag;
  by_tag_[{a.peer, a.tag}] = a.id;
  gone_tags_.erase({a.peer, a.tag});
  ++agents_on_peer_[a.peer];
  if (role == Role::skill) skills_[a.name] = a.id;
  if (role == Role::sensor) sensors_[a.name] = a.id;
}

void Registry::stop_spreading() {
  spreading_ = false;
  spread_until_ = net_.steps();
}

}  // namespace asn::reg
