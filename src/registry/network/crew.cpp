#include "crew.hpp"

namespace asn::net {

namespace {

void relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

// Until `a` differs from `old`: spinning for up to Crew::kSpin, then asleep.
template <class T>
void wait_change(const std::atomic<T>& a, T old) {
  const auto until = std::chrono::steady_clock::now() + Crew::kSpin;
  for (unsigned i = 1; a.load(std::memory_order_acquire) == old; ++i) {
    relax();
    if (i % 64 == 0 && std::chrono::steady_clock::now() > until) {
      a.wait(old, std::memory_order_acquire);
      return;
    }
  }
}

}  // namespace

Crew::Crew(unsigned size) : size_(size < 1 ? 1 : size) {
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
  for (unsigned b; (b = busy_.load(std::memory_order_acquire)) != 0;) wait_change(busy_, b);
}

void Crew::sync() {
  const std::uint64_t passed = passed_.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == size_) {
    arrived_.store(0, std::memory_order_relaxed);  // before anyone can arrive at the next one
    passed_.fetch_add(1, std::memory_order_release);
    passed_.notify_all();
    return;
  }
  wait_change(passed_, passed);
}

void Crew::helper(unsigned part) {
  std::uint64_t seen = 0;
  for (;;) {
    wait_change(round_, seen);  // until a new round starts
    seen = round_.load(std::memory_order_acquire);
    if (stop_.load()) return;
    (*job_)(part);
    if (busy_.fetch_sub(1, std::memory_order_acq_rel) == 1) busy_.notify_one();
  }
}

}  // namespace asn::net
