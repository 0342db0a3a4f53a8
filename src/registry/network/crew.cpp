#include "crew.hpp"

namespace asn::net {

Crew::Crew(unsigned size) : size_(size < 1 ? 1 : size), barrier_(size_) {
  for (unsigned part = 1; part < size_; ++part) helpers_.emplace_back([this, part] { helper(part); });
}

Crew::~Crew() {
  stop_.store(true);
  round_.fetch_add(1, std::memory_order_release);
  round_.notify_all();
  for (std::thread& t : helpers_) t.join();
}

void Crew::run(const std::function<void(unsigned)>& job) {
  job_ = &job;
  busy_.store(size_ - 1, std::memory_order_relaxed);
  round_.fetch_add(1, std::memory_order_release);  // publishes job_ and busy_
  round_.notify_all();
  job(0);
  for (unsigned b; (b = busy_.load(std::memory_order_acquire)) != 0;) busy_.wait(b);
}

void Crew::helper(unsigned part) {
  std::uint64_t seen = 0;
  for (;;) {
    round_.wait(seen, std::memory_order_acquire);  // until a new round starts
    seen = round_.load(std::memory_order_acquire);
    if (stop_.load()) return;
    (*job_)(part);
    if (busy_.fetch_sub(1, std::memory_order_acq_rel) == 1) busy_.notify_one();
  }
}

}  // namespace asn::net
