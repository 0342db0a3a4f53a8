#include "support/agent_client.hpp"

#include <stdexcept>

namespace asn::test {

using appcom::Frame;

AgentClient::AgentClient(const std::string& host, std::uint16_t port) {
  std::error_code ec;
  std::string why;
  conn_ = appcom::Connection::connect(host, port, std::chrono::seconds(10), ec, &why);
  if (!conn_) throw std::runtime_error("cannot connect to registry: " + why);
}

std::uint32_t AgentClient::send_request(std::uint32_t tag, const std::string& command) {
  Frame f;
  f.flags = appcom::kString | appcom::kReplyExpected;
  f.source = tag;
  f.seq = conn_->next_seq();
  f.payload = command;
  if (conn_->send(f)) return 0;
  return f.seq;
}

Reply AgentClient::await(std::uint32_t seq, std::chrono::milliseconds timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    for (auto it = replies_.begin(); it != replies_.end(); ++it) {
      if (it->seq == seq) {
        Reply r{!it->has(appcom::kError), false, it->payload};
        replies_.erase(it);
        return r;
      }
    }
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (seq == 0 || left.count() <= 0 || conn_->closed()) return Reply{false, true, "no reply"};
    Frame f;
    if (conn_->receive(f, left)) continue;
    dispatch(f);
  }
}

Reply AgentClient::request(std::uint32_t tag, const std::string& command,
                           std::chrono::milliseconds timeout) {
  return await(send_request(tag, command), timeout);
}

void AgentClient::mute(std::uint32_t tag, bool on) {
  if (on) {
    muted_.insert(tag);
  } else {
    muted_.erase(tag);
  }
}

void AgentClient::fail(std::uint32_t tag, bool on) {
  if (on) {
    failing_.insert(tag);
  } else {
    failing_.erase(tag);
  }
}

void AgentClient::dispatch(const Frame& f) {
  if (f.has(appcom::kReply)) {
    replies_.push_back(f);
    return;
  }
  Message m{f.destination, f.seq, f.has(appcom::kReplyExpected), f.payload};
  received_.push_back(m);
  if (on_message) on_message(m);
  if (m.reply_expected && !muted_.count(m.tag)) {
    const bool failing = failing_.count(m.tag) != 0;
    Frame r = appcom::make_reply(f, failing ? "it failed" : "ok", failing);
    r.flags |= appcom::kString;
    conn_->send(r);
  }
}

bool AgentClient::wait_for(const std::function<bool(const Message&)>& pred,
                           std::chrono::milliseconds timeout, std::size_t from) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    for (std::size_t i = from; i < received_.size(); ++i) {
      if (pred(received_[i])) return true;
    }
    from = received_.size();
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || conn_->closed()) return false;
    Frame f;
    if (conn_->receive(f, left)) continue;
    dispatch(f);
  }
}

void AgentClient::pump(std::chrono::milliseconds for_at_most) {
  wait_for([](const Message&) { return false; }, for_at_most, received_.size());
}

}  // namespace asn::test
