// A few threads that work on one job together: run(job) calls job(0) on
// the calling thread and job(1) .. job(size()-1) on the helpers, and
// returns when every part is done. Inside a job, sync() waits until every
// member has reached it (a barrier between the phases of a step). Helpers
// sleep between jobs.
#pragma once

#include <atomic>
#include <barrier>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace asn::net {

class Crew {
 public:
  explicit Crew(unsigned size);  // size >= 1: the caller and size-1 helpers
  ~Crew();
  Crew(const Crew&) = delete;
  Crew& operator=(const Crew&) = delete;

  unsigned size() const { return size_; }
  void run(const std::function<void(unsigned)>& job);
  void sync() { barrier_.arrive_and_wait(); }

 private:
  void helper(unsigned part);

  unsigned size_;
  std::barrier<> barrier_;
  const std::function<void(unsigned)>* job_ = nullptr;
  std::atomic<std::uint64_t> round_{0};  // bumped to start a job
  std::atomic<unsigned> busy_{0};        // helpers still on the current job
  std::atomic<bool> stop_{false};
  std::vector<std::thread> helpers_;
};

}  // namespace asn::net
