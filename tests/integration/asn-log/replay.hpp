// Produces real JSONL traces for the tests: one of the thesis' four logged
// runs (spec/thesis-logs.json) replayed through the real skill network with
// the real JSONL writer attached, exactly as a registry would log it.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace asnlog_test {

// spec/thesis-logs.json, parsed once.
const nlohmann::json& thesis_logs();

// Replays example `name` ("cat", "dude-take2", ...) into `path`; returns an
// error text, empty on success.
std::string replay(const std::string& name, const std::string& path);

// The same run as an `asnr --script` file: parameters, registrations, then
// the event timeline with ASNR-spread-for between the events.
std::string thesis_script(const std::string& name);

}  // namespace asnlog_test
