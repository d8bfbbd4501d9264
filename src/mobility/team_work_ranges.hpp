#pragma once
// Shares out one loop's items over the threads of an OpenMP team by the static schedule's runs,
// then lets a thread that has finished its own run take what is left of the others'. For the
// additive subdomain solves (near_contact_preconditioner.cpp): few subdomains split unevenly
// (nine at N = 859: 5 : 4), and a VM's two CPUs can differ in speed by up to 1.8× and swap
// within minutes, so a split fixed in advance leaves one thread waiting at the barrier.
// Each run is one 64-bit word (first << 32 | last) on a cache line of its own: its owner takes
// items from the front, a thief from the end nearest its own run, both by compare-and-swap, so
// every item is taken exactly once; the owner's swaps stay in its own cache until a thief comes.
// Private to src/mobility.
#include <atomic>
#include <cstdint>
#include <memory>

namespace lubdyn::mobility {

class TeamWorkRanges {
 public:
  /// Room for teams of up to `capacity` threads.
  explicit TeamWorkRanges(int capacity) : capacity_(capacity < 1 ? 1 : capacity), runs_(new Run[static_cast<std::size_t>(capacity_)]) {}
  int capacity() const { return capacity_; }

  /// Called by every thread of a team of `team`, `thread` its number, with its static run
  /// [first, last) of the items (the runs of the team cover every item once): body(item) for
  /// each item this thread takes, its own run's first, then others'. No barrier: every item
  /// has been taken by some thread once all have returned, and the caller's barrier after the
  /// loop publishes what the bodies wrote. Between two calls the team must meet a barrier (a
  /// thread still stealing from the last call's runs would otherwise see the next call's). A
  /// team of one, or one larger than capacity(), runs the static runs alone, in a plain loop
  /// (one thread with a compare-and-swap per item: 1.011× the time at N = 859).
  template <class Body>
  void run(int first, int last, int team, int thread, Body body) {
    if (team == 1 || team > capacity_) {
      for (int item = first; item < last; ++item) body(item);
      return;
    }
    std::atomic<std::uint64_t>& own = runs_[static_cast<std::size_t>(thread)].bounds;
    own.store(pack(first, last), std::memory_order_relaxed);
    for (int item; (item = take(own, /*from_front=*/true)) >= 0;) body(item);
    // Then the nearest runs first: the subdomains there share most of this thread's particles.
    for (int distance = 1; distance < team; ++distance)
      for (const int victim : {thread + distance, thread - distance}) {
        if (victim < 0 || victim >= team) continue;
        std::atomic<std::uint64_t>& other = runs_[static_cast<std::size_t>(victim)].bounds;
        for (int item; (item = take(other, /*from_front=*/victim > thread)) >= 0;) body(item);
      }
  }

 private:
  static std::uint64_t pack(int first, int last) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(first)) << 32 | static_cast<std::uint32_t>(last);
  }
  /// One item off the front or the end of `bounds`, or −1 when it is empty. A run that its
  /// owner has not yet set for this call still holds the last call's, which is empty.
  static int take(std::atomic<std::uint64_t>& bounds, bool from_front) {
    std::uint64_t seen = bounds.load(std::memory_order_relaxed);
    for (;;) {
      const int first = static_cast<int>(seen >> 32), last = static_cast<int>(seen & 0xffffffffu);
      if (first >= last) return -1;
      const std::uint64_t rest = from_front ? pack(first + 1, last) : pack(first, last - 1);
      if (bounds.compare_exchange_weak(seen, rest, std::memory_order_relaxed)) return from_front ? first : last - 1;
    }
  }
  struct alignas(64) Run {
    std::atomic<std::uint64_t> bounds{0};
  };
  int capacity_;
  std::unique_ptr<Run[]> runs_;
};

}  // namespace lubdyn::mobility
