// A client that speaks the registry's real protocol over appcom, for
// tests: many agents (tags) on one connection, requests that wait for
// their answer, and automatic answers to what the registry sends
// (ASNA-execute, ASNA-ping, ASNA-tick), which are also recorded.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "appcom/connection.hpp"

namespace asn::test {

struct Reply {
  bool ok = false;       // false: an error reply, or no reply at all (timed_out)
  bool timed_out = false;
  std::string text;
};

// One message the registry sent to an agent.
struct Message {
  std::uint32_t tag = 0;  // the agent it is for
  std::uint32_t seq = 0;
  bool reply_expected = false;
  std::string payload;    // "ASNA-execute 36", "ASNA-ping", ...
};

class AgentClient {
 public:
  // Throws std::runtime_error naming the address if it cannot connect.
  AgentClient(const std::string& host, std::uint16_t port);

  // Sends `command` from agent `tag` and waits for the answer, answering
  // and recording whatever the registry sends meanwhile.
  Reply request(std::uint32_t tag, const std::string& command,
                std::chrono::milliseconds timeout = std::chrono::seconds(120));
  // The same in two halves, so many requests can be in flight.
  std::uint32_t send_request(std::uint32_t tag, const std::string& command);
  Reply await(std::uint32_t seq, std::chrono::milliseconds timeout = std::chrono::seconds(120));

  // A muted agent stops answering the registry (its messages are still recorded).
  void mute(std::uint32_t tag, bool on = true);
  // A failing agent answers every message with an error (a skill whose body failed).
  void fail(std::uint32_t tag, bool on = true);
  // Called for every message from the registry, before the automatic answer.
  std::function<void(const Message&)> on_message;
  const std::vector<Message>& received() const { return received_; }
  // Handles incoming frames until pred holds for a message received at index
  // >= from, or the timeout passes (false).
  bool wait_for(const std::function<bool(const Message&)>& pred, std::chrono::milliseconds timeout,
                std::size_t from = 0);
  // Handles incoming frames for up to `for_at_most`.
  void pump(std::chrono::milliseconds for_at_most);
  // True once the registry closed the connection.
  bool closed() const { return conn_->closed(); }

  appcom::Connection& connection() { return *conn_; }

 private:
  void dispatch(const appcom::Frame& f);
  std::unique_ptr<appcom::Connection> conn_;
  std::set<std::uint32_t> muted_;
  std::set<std::uint32_t> failing_;
  std::vector<Message> received_;
  std::vector<appcom::Frame> replies_;  // answers that arrived before they were awaited
};

}  // namespace asn::test
