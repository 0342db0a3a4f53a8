// Where the registry's messages to its agents go. The server delivers them
// over appcom; in --script mode there is no outbox and the registry only
// logs what it would have sent.
#pragma once

#include <cstdint>
#include <string>

#include "asn/dispatcher/agent.hpp"

namespace asn::reg {

class Outbox {
 public:
  virtual ~Outbox() = default;
  // Sends `payload` to the agent. With expect_reply, returns the sequence
  // number its answer will carry (0 if it could not be sent).
  virtual std::uint32_t send(const Agent& agent, const std::string& payload, bool expect_reply) = 0;
  // The agent is gone: forget its tag, and close its connection when no
  // agent is left on it.
  virtual void forget(const Agent& agent) = 0;
  // "HOST PORT" this registry listens on.
  virtual std::string info() const = 0;
  // Stop serving once the current answers are written.
  virtual void shutdown() = 0;
};

}  // namespace asn::reg
