#include "message_history.hpp"

namespace asna {

void MessageHistory::add(MessageRecord r) {
    records_.push_back(std::move(r));
    while (records_.size() > limit_) records_.pop_front();
}

}  // namespace asna
