#pragma once
// Every message an agent sent or received, newest last, bounded so a long run cannot grow
// without limit.
#include <cstddef>
#include <deque>
#include <string>

namespace asna {

struct MessageRecord {
    double time;         // seconds since the epoch
    std::string dir;     // "sent" or "received"
    std::string handle;  // the agent's handle, or "-" for the process itself
    std::string text;    // the payload; replies read "reply: ...", errors "error: ..."
};

class MessageHistory {
public:
    explicit MessageHistory(std::size_t limit) : limit_(limit) {}
    void add(MessageRecord r);
    const std::deque<MessageRecord>& records() const { return records_; }
    std::size_t limit() const { return limit_; }

private:
    std::size_t limit_;
    std::deque<MessageRecord> records_;
};

}  // namespace asna
