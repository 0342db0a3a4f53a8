// Runs of a served registry. A run ends when its last agent leaves: what
// is left (a step count, a lowered threshold, parameters a control agent
// set) belongs to the dude that is gone. The next agent to register begins
// a new run as a newly spawned registry would: a fresh network, tunables
// and role interpreters, and new logs, the ended run's kept beside them
// as NAME.log.N / NAME.jsonl.N. So a script run twice against one registry
// name gives the same run twice.
#include <tcl.h>

#include <filesystem>

#include "appcom/log.hpp"
#include "asn/dispatcher/registry.hpp"

namespace asn::reg {

void Registry::end_run() {
  const std::string why = "the last agent has left";
  note(why + ": run " + std::to_string(run_) + " ends at step " + std::to_string(net_.steps()) +
       " (the next agent to register begins a new run, with new logs)");
  record("run-ended", json_field("reason", why));
  spreading_ = false;
  spread_until_ = 0;
  step_waiting_.clear();
  run_ended_ = true;
}

void Registry::begin_run() {
  run_ended_ = false;
  ++run_;
  set_logging(Logging::off);  // off the old network before it goes
  net_ = asn::net::Network();
  tunables_ = Tunables{};
  net_.set_threads(tunables_.threads);
  for (auto& [role, interp] : interps_) Tcl_DeleteInterp(interp);
  interps_.clear();
  if (plog_) plog_->info(name_ + ": run " + std::to_string(run_) + " begins");
  if (log_base_.empty()) return;
  text_.reset();
  jsonl_.reset();
  jsonl_sink_.reset();
  // A log that failed is kept ending with its last whole line.
  if (text_fault_.failed) cut_failed_log(false);
  if (jsonl_fault_.failed) cut_failed_log(true);
  if (text_file_) std::fclose(text_file_);
  if (jsonl_file_) std::fclose(jsonl_file_);
  text_file_ = jsonl_file_ = nullptr;
  std::string err;
  if (!open_logs(std::filesystem::path(log_base_).parent_path().string(), err) && plog_)
    plog_->error(name_ + ": " + err + "; run " + std::to_string(run_) + " is not logged");
}

}  // namespace asn::reg
