// A few threads that work on one job together: run(job) calls job(0) on
// the calling thread and job(1) .. job(size()-1) on the helpers, and
// returns when every part is done. Inside a job, sync() waits until every
// member has reached it (a barrier between the phases of a step).
//
// Waiting spins for a while before it sleeps: a step's phases end a few
// hundred microseconds apart, and waking a sleeping thread costs tens of
// microseconds on a virtual machine, so a helper between two steps of a
// busy network never sleeps, and an idle one sleeps after kSpin.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace asn::net {

class Crew {
 public:
  static constexpr std::chrono::microseconds kSpin{300};

  explicit Crew(unsigned size);  // size >= 1: the caller and size-1 helpers
  ~Crew();
  Crew(const Crew&) = delete;
  Crew& operator=(const Crew&) = delete;

  unsigned size() const { return size_; }
  void run(const std::function<void(unsigned)>& job);
  void sync();

 private:
  void helper(unsigned part);

  unsigned size_;
  const std::function<void(unsigned)>* job_ = nullptr;
  std::atomic<std::uint64_t> round_{0};    // bumped to start a job
  std::atomic<unsigned> busy_{0};          // helpers still on the current job
  std::atomic<unsigned> arrived_{0};       // members at the current barrier
  std::atomic<std::uint64_t> passed_{0};   // barriers passed
  std::atomic<bool> stop_{false};
  std::vector<std::thread> helpers_;
};

}  // namespace asn::net
