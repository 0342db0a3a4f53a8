// One dude: the skill network, its agents, the safe interpreters their
// messages are evaluated in, and the logs. It owns no socket and no clock
// of its own: the server (or the script runner) calls evaluate() for each
// message, step() when a step is due and check_disabled() when the disabled
// agents should be checked, in the order of the thesis' Appendix A.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <cstdio>
#include <deque>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "asn/dispatcher/agent.hpp"
#include "asn/dispatcher/outbox.hpp"
#include "asn/dispatcher/tunables.hpp"
#include "asn/logs/jsonl_log.hpp"
#include "asn/logs/text_log.hpp"
#include "asn/network/network.hpp"

struct Tcl_Interp;

namespace appcom {
class Log;
}

namespace asn::reg {

// Who sent the message being evaluated.
struct Caller {
  Role role = Role::script;
  std::uint64_t agent = 0;  // 0 for newcomers, the daemon and scripts
  std::uint64_t peer = 0;   // the connection it came on (0: none)
  std::uint32_t tag = 0;
};

struct Outcome {
  bool ok = true;
  std::string text;                // the answer, or the error message
  std::uint64_t reply_at_step = 0; // non-zero: answer once this step has run
  int line = 0;                    // failed: the line of the message the failing command is on (0: unknown)
  bool returned = false;           // a script's command ended in a top-level `return`: the script ends
};

// ,"key":"value" with the value escaped for JSON.
std::string json_field(std::string_view key, std::string_view value);

class Registry {
 public:
  // outbox may be null (script mode); plog is the process log (may be null).
  Registry(std::string name, Outbox* outbox, appcom::Log* plog);
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  const std::string& name() const { return name_; }

  // Creates dir if missing and opens NAME.log and NAME.jsonl there, one
  // run per file: a script's are overwritten; a served registry first keeps
  // the ones an earlier registry of its name left (keep_earlier_logs).
  bool open_logs(const std::string& dir, std::string& err);
  // Whether the last open_logs failed because another registry of this name
  // holds the logs (its lock on NAME.jsonl), rather than for a folder or a file.
  bool logs_taken() const { return logs_taken_; }
  // The text log (or the JSONL trace) was removed under the running
  // registry: opens a new file at its path (creating the directory again)
  // and begins it with a note and the network as it is now (Network::replay),
  // so it reads on its own. Returns the new file, or null with why.
  std::FILE* reopen_log(bool jsonl, std::string& why);
  // Writes out what the logs hold in their buffers (the server calls it
  // before every message it sends and at the end of every turn of its
  // loop, so nothing waits in a buffer while it sleeps). A log whose
  // writes failed takes nothing more until resume_log.
  void flush_logs();
  // A log whose writes failed (a full disk): why, and the step up to which
  // it held everything.
  struct WriteFault {
    bool failed = false;
    int err = 0;
    std::uint64_t whole = 0;  // while not failed: the step up to which every write went through
    off_t size = 0;           // the file's size when the failure was seen
  };
  const WriteFault& write_fault(bool jsonl) const { return jsonl ? jsonl_fault_ : text_fault_; }
  // Goes on with a log whose writes failed: cuts it after its last whole
  // line and begins what follows with a note and the network as it is now.
  // False, the file cut back again, while it still takes no writes.
  bool resume_log(bool jsonl);

  // Where the logs are written: {DIR/NAME.log DIR/NAME.jsonl}, absolute
  // (empty before open_logs).
  std::vector<std::string> log_paths() const;

  // The open log files (null before open_logs), for watching them.
  std::FILE* text_file() const { return text_file_; }
  std::FILE* jsonl_file() const { return jsonl_file_; }

  // Evaluates one message in the caller's role interpreter and logs it.
  Outcome evaluate(const Caller& caller, std::string_view script);

  // --- The inner loop's parts ------------------------------------------
  // Spreading is on or steps are owed, and (in lockstep) every answer the
  // previous step asked for has come in.
  bool wants_step() const;
  bool spreading() const { return spreading_ || spread_until_ > net_.steps(); }
  void step();
  std::uint64_t steps() const { return net_.steps(); }
  // Pings agents that have nothing outstanding, marks disabled those that
  // let a message go unanswered past the timeout, amputates after the
  // configured misses.
  void check_disabled(Clock::time_point now);
  // An agent answered the message with this seq.
  void answered(std::uint64_t agent, std::uint32_t seq, bool error, const std::string& text);
  // Its connection broke or sent garbage: every agent on it goes at once.
  void peer_lost(std::uint64_t peer, const std::string& reason);
  // tell: send the agent ASNA-amputated (not when it asked to leave: its answer says so).
  void amputate_agent(std::uint64_t id, const std::string& reason, bool tell = true);
  // A goal registered by several agents is one goal: it leaves the network
  // with the last agent that holds it. Called before holder lets go.
  void release_goal(const Agent& holder);

  // --- What the commands and the server look up --------------------------
  asn::net::Network& net() { return net_; }
  Tunables& tunables() { return tunables_; }
  const Tunables& tunables() const { return tunables_; }
  Agent* agent(std::uint64_t id);
  Agent* agent_at(std::uint64_t peer, std::uint32_t tag);
  // The agent hosting a skill / sensor, or null.
  Agent* agent_named(Role role, std::string_view name);
  // The agents holding the goal p = v, oldest first.
  std::vector<Agent*> goal_agents(std::string_view p, std::string_view v);
  // How a skill agent's last execution ended ("was completed at step 12 by control agent 1",
  // "ended at step 40: its ASNA-execute was ..."), told to a completion that finds the skill not
  // executing; "" before its first. Kept beside the agents: most skills never execute.
  void execution_ended(const Agent& a, std::string how) { ended_[a.id] = std::move(how); }
  std::string how_ended(const Agent& a) const;
  std::size_t agent_count() const { return agents_.size(); }
  std::vector<const Agent*> agents_in_order() const;
  bool has_agents_on(std::uint64_t peer) const;
  // Creates the agent for a registration from the network (no-op for
  // scripts, whose declarations have no channel).
  void add_agent(const Caller& caller, Role role, std::string name, std::string value);
  const Caller& caller() const { return caller_; }
  Outbox* outbox() { return outbox_; }
  // A script's command failing in interp: the line it is on, for the script's error (the first
  // failure of a message counts; a failure inside a loop's body is on a line of its own).
  void command_failed(Tcl_Interp* interp);

  // Spreading control.
  // ASNR-spread-for from an agent: answer when this step has run.
  void defer_reply(std::uint64_t step) { reply_step_ = step; }
  void spread_for(std::uint64_t n) { spread_until_ = std::max(spread_until_, net_.steps() + n); }
  void start_spreading() { spreading_ = true; }
  void stop_spreading();
  bool script_mode() const { return outbox_ == nullptr; }
  // A script's steps stop early once *flag is set (a signal asked to stop).
  void stop_on(const volatile bool* flag) { stop_ = flag; }
  bool stopping() const { return stop_ != nullptr && *stop_; }
  void set_logging(Logging l);
  // ASNR-set logging: a log switched on again mid-run goes on, as a log
  // opened again begins, with a note and the network as it is now (its
  // "reopened" record in the trace), so that it reads on its own again.
  void switch_logging(Logging l);
  // Both logs list a step's flows only up to this many (0: all).
  void set_flow_limit(std::uint64_t limit);

  // A served registry's runs (registry_runs.cpp): the run ends when its
  // last agent leaves, and the next newcomer begins a new one with a fresh
  // network, tunables and logs. Numbered from 1.
  std::uint64_t run() const { return run_; }
  bool run_ended() const { return run_ended_; }

  // Log lines the commands write themselves.
  void note(const std::string& text);           // text log + process log
  // {"type":TYPE,"step":N<fields>}; fields is "" or starts with a comma.
  void record(std::string_view type, const std::string& fields);
  void show(const std::string& text);           // ASNR-show-*: text log

 private:
  Tcl_Interp* role_interp(Role r);
  void send_execute(const std::string& skill, std::uint64_t step);
  void send_ticks(std::uint64_t step);
  void expect(Agent& a, std::uint32_t seq, bool step_message, bool execute = false, bool tick = false);
  // A skill's ASNA-execute was answered with an error, or not in time: that
  // execution is over, as if the skill had reported completion.
  void execution_failed(Agent& a, const std::string& why);
  void forget_agent(Agent& a);
  void end_run();
  void begin_run();
  // Begins what the trace (or the text log) holds from now on with `header`,
  // the threshold and the network as it is now (Network::replay).
  void begin_anew(bool jsonl, const std::string& header);

  std::string name_;
  Outbox* outbox_;
  appcom::Log* plog_;
  asn::net::Network net_;
  Tunables tunables_;
  Caller caller_;
  std::uint64_t reply_step_ = 0;
  std::string_view evaluating_;  // the message under evaluation
  int failed_line_ = 0;          // where in it a command failed first (0: none known)

  // Ordered by id, which is registration order: no sorting to walk them.
  // A map's nodes stay put, so the name indexes below can view the names.
  std::map<std::uint64_t, Agent> agents_;
  struct TagHash {
    std::size_t operator()(const std::pair<std::uint64_t, std::uint32_t>& k) const {
      return std::hash<std::uint64_t>()(k.first * 0x9e3779b97f4a7c15ull ^ k.second);
    }
  };
  std::unordered_map<std::pair<std::uint64_t, std::uint32_t>, std::uint64_t, TagHash> by_tag_;
  std::unordered_map<std::uint64_t, std::size_t> agents_on_peer_;  // peer -> how many agents
  std::unordered_map<std::string_view, std::uint64_t> skills_, sensors_;  // views of Agent::name
  std::uint64_t next_agent_ = 1;
  std::unordered_map<std::uint64_t, std::string> ended_;  // execution_ended(), by agent id
  std::set<std::pair<std::uint64_t, std::uint32_t>> step_waiting_;  // lockstep: agent, seq
  // The last kGoneTags tags whose agent was amputated, with who it was and why: a message its
  // agent sent before it heard of that (a completion on its way) is told so, not only that a
  // newcomer must register first. A tag that registers again, or its connection closing, drops it.
  static constexpr std::size_t kGoneTags = 256;
  struct GoneTag {
    std::uint64_t serial = 0;
    std::string what;  // "skill <s5>, was amputated: amputated by request"
  };
  std::unordered_map<std::pair<std::uint64_t, std::uint32_t>, GoneTag, TagHash> gone_tags_;
  std::deque<std::pair<std::pair<std::uint64_t, std::uint32_t>, std::uint64_t>> gone_order_;
  std::uint64_t gone_serial_ = 0;
  std::uint64_t lost_peer_ = 0;  // the connection whose agents peer_lost() is amputating
  void remember_gone(const Agent& a, const std::string& reason);

  bool spreading_ = false;
  std::uint64_t spread_until_ = 0;
  const volatile bool* stop_ = nullptr;
  std::uint64_t run_ = 1;
  bool run_ended_ = false;

  Tcl_Interp* master_ = nullptr;
  std::map<Role, Tcl_Interp*> interps_;

  std::FILE* open_log_file(const std::string& path, std::vector<char>& buf);
  // Renames the logs an earlier registry of this name left at the logs'
  // paths to NAME.log.N / NAME.jsonl.N (N the first number free for both);
  // returns what it did, for the process log ("" if there was nothing).
  std::string keep_earlier_logs();

  // Notes a log's first failed write (flush_logs, and each step of a script).
  void watch_writes();
  // Cuts a log whose writes failed after its last whole line, and drops
  // what its buffer holds: false if it cannot.
  bool cut_failed_log(bool jsonl);
  WriteFault text_fault_, jsonl_fault_;

  bool logs_taken_ = false;
  std::string log_base_;  // DIR/NAME, the logs' paths without .log / .jsonl
  std::FILE* text_file_ = nullptr;
  std::FILE* jsonl_file_ = nullptr;
  std::unique_ptr<asn::logs::TextLog> text_;
  std::unique_ptr<asn::logs::JsonlLog> jsonl_;
  std::unique_ptr<asn::logs::Sink> jsonl_sink_;  // the dispatcher's own records
  // The log files' stdio buffers: glibc ignores setvbuf's size unless it is
  // given the buffer (it would use 4 KiB, a write(2) per 4 KiB of log).
  std::vector<char> text_buf_, jsonl_buf_;
  std::string record_;  // reused for the dispatcher's own records
  Logging attached_ = Logging::off;
};

}  // namespace asn::reg
