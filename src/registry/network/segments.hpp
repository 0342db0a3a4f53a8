// Many small growable arrays (segments) packed into one contiguous store, so
// a pass over the segments in id order reads memory in order instead of
// chasing one heap block per array. A segment that outgrows its room moves
// to the end of the store with twice the room; the room it left is reclaimed
// by compacting the store, in id order, once more of it is dead than alive.
// Spans stay valid until the next push, add or remove. A segment's room is
// kept apart from its offset and length: the step reads only those.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace asn::net {

template <class T>
class Segments {
 public:
  // growable: segments get spare room when compacted (lists that grow one
  // element at a time); otherwise each keeps exactly its size.
  explicit Segments(bool growable) : growable_(growable) {}

  std::size_t count() const { return seg_.size(); }
  std::span<T> at(std::uint32_t s) { return {store_.data() + seg_[s].off, seg_[s].len}; }
  std::span<const T> at(std::uint32_t s) const {
    return {store_.data() + seg_[s].off, seg_[s].len};
  }
  std::size_t size(std::uint32_t s) const { return seg_[s].len; }

  // A new segment with id count(), holding `items`, with no spare room.
  void add(std::span<const T> items) {
    seg_.push_back(Seg{static_cast<std::uint32_t>(store_.size()),
                       static_cast<std::uint32_t>(items.size())});
    cap_.push_back(static_cast<std::uint32_t>(items.size()));
    store_.insert(store_.end(), items.begin(), items.end());
  }

  // Appends v to segment s.
  void push(std::uint32_t s, const T& v) {
    Seg& g = seg_[s];
    if (g.len == cap_[s]) {
      const std::uint32_t room = cap_[s] < 2 ? 2 : 2 * cap_[s];
      const auto off = static_cast<std::uint32_t>(store_.size());
      store_.resize(store_.size() + room);
      for (std::uint32_t i = 0; i < g.len; ++i) store_[off + i] = store_[g.off + i];
      dead_ += cap_[s];
      g.off = off;
      cap_[s] = room;
      if (dead_ > store_.size() / 2) compact();
    }
    Seg& h = seg_[s];  // compact() keeps the headers, but not their offsets
    store_[h.off + h.len++] = v;
  }

  // Drops segment s's last element (the caller swaps what it removes there).
  void pop(std::uint32_t s) { --seg_[s].len; }

  // Removes segment `hole`; the last segment takes its id (swap-remove).
  void remove(std::uint32_t hole) {
    dead_ += cap_[hole];
    seg_[hole] = seg_.back();
    cap_[hole] = cap_.back();
    seg_.pop_back();
    cap_.pop_back();
    if (dead_ > store_.size() / 2) compact();
  }

  // Bytes held, for memory reports.
  std::size_t bytes() const {
    return seg_.capacity() * sizeof(Seg) + cap_.capacity() * sizeof(std::uint32_t) +
           store_.capacity() * sizeof(T);
  }

 private:
  struct Seg {
    std::uint32_t off = 0, len = 0;
  };

  // Rewrites the store in id order.
  void compact() {
    std::vector<T> next;
    std::size_t total = 0;
    for (const Seg& g : seg_) total += g.len + room(g.len);
    next.reserve(total);
    for (std::size_t s = 0; s < seg_.size(); ++s) {
      Seg& g = seg_[s];
      const auto off = static_cast<std::uint32_t>(next.size());
      next.insert(next.end(), store_.begin() + g.off, store_.begin() + g.off + g.len);
      g.off = off;
      cap_[s] = g.len + room(g.len);
      next.resize(off + cap_[s]);
    }
    store_ = std::move(next);
    dead_ = 0;
  }

  std::uint32_t room(std::uint32_t len) const { return growable_ ? len / 4 + 1 : 0; }

  bool growable_;
  std::vector<Seg> seg_;
  std::vector<std::uint32_t> cap_;  // each segment's room, by id
  std::vector<T> store_;
  std::size_t dead_ = 0;
};

}  // namespace asn::net
