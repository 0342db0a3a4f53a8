// What one skill is owed by its conflicters in one step, summed per
// conflicter in the order they are first met (the order the 1991 log
// printed them), each sum clamped once by the caller. Debts are appended
// as met and folded once, at the end of the skill. Most skills meet a
// handful of conflicters and none twice: one bit per slot (modulo 64)
// tells when no slot can have come twice, and then there is nothing to
// fold. Otherwise a short list is folded by scanning it, which reads no
// other memory, and a longer one through a per-slot index, so a skill
// that meets thousands still pays a constant per debt.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace asn::net {

class Debts {
 public:
  struct Debt {
    std::uint32_t slot;  // who owes
    std::uint32_t via;   // the proposition it was first met through
    double amount;
  };

  // For a network of `slots` skills (once per step).
  void size_for(std::size_t slots) {
    if (mark_.size() < slots) mark_.resize(slots);
  }

  // The next skill's debts.
  void start() {
    size_ = 0;
    seen_ = twice_ = 0;
  }

  // Small enough to be inlined into the step's inner loop; the rare
  // growth of the list is out of line.
  void add(std::uint32_t slot, std::uint32_t via, double amount) {
    const std::uint64_t bit = std::uint64_t{1} << (slot & 63);
    twice_ |= seen_ & bit;
    seen_ |= bit;
    if (size_ == list_.size()) grow();
    list_[size_++] = {slot, via, amount};
  }

  // One debt per conflicter, each the sum of its parts in the order added.
  std::span<const Debt> fold() {
    if (twice_ != 0) size_ = size_ <= kScan ? fold_by_scan() : fold_by_index();
    return {list_.data(), size_};
  }

 private:
  static constexpr std::size_t kScan = 16;
  struct Mark {
    std::uint32_t stamp = 0, index = 0;
  };

  [[gnu::noinline]] void grow() { list_.resize(list_.empty() ? 16 : 2 * list_.size()); }

  std::size_t fold_by_scan() {
    std::size_t kept = 0;
    for (std::size_t j = 0; j < size_; ++j) {
      const Debt d = list_[j];
      std::size_t i = 0;
      while (i < kept && list_[i].slot != d.slot) ++i;
      if (i < kept)
        list_[i].amount += d.amount;
      else
        list_[kept++] = d;
    }
    return kept;
  }

  std::size_t fold_by_index() {
    if (++stamp_ == 0) {  // wrapped: no old mark may match the new stamps
      for (Mark& m : mark_) m.stamp = 0;
      stamp_ = 1;
    }
    std::size_t kept = 0;
    for (std::size_t j = 0; j < size_; ++j) {
      const Debt d = list_[j];
      Mark& m = mark_[d.slot];
      if (m.stamp == stamp_) {
        list_[m.index].amount += d.amount;
      } else {
        m = {stamp_, static_cast<std::uint32_t>(kept)};
        list_[kept++] = d;
      }
    }
    return kept;
  }

  std::vector<Debt> list_;  // room; the first size_ are this skill's
  std::size_t size_ = 0;
  std::vector<Mark> mark_;
  std::uint64_t seen_ = 0, twice_ = 0;  // slots met, and met again, modulo 64
  std::uint32_t stamp_ = 0;
};

}  // namespace asn::net
