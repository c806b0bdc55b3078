#pragma once
// How a loop over particles is split into one contiguous range per thread, adapted to the speeds
// the threads showed on the last passes. The split starts from equal work (by a work estimate per
// particle) and moves work from a thread that took longer to one that finished early: the
// estimate misses part of the real cost (candidates outside the support cost less than those in
// it), and on a virtual machine one CPU can be slower than the other for minutes. Every
// particle's result is the same whichever thread computes it, so the split changes no result,
// only the time.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sloshwing::fuel_sph {

class ThreadShares {
 public:
  // Shares for `threads` threads: kept when the count is the one of the last pass, else equal.
  void prepare(int threads) {
    if (static_cast<int>(share_.size()) == threads) return;
    share_.assign(static_cast<std::size_t>(threads), 1.0 / threads);
    accumulate();
  }

  // First index of thread t's range, for `work_before` the running work over the n items
  // (work_before[k] = work of items 0 .. k-1, size n + 1).
  std::size_t start(int t, const std::vector<std::uint64_t>& work_before) const {
    const std::size_t n = work_before.size() - 1;
    if (t <= 0) return 0;
    if (t >= static_cast<int>(share_.size())) return n;
    const auto target =
        static_cast<std::uint64_t>(cumulative_[static_cast<std::size_t>(t)] * static_cast<double>(work_before.back()));
    return static_cast<std::size_t>(std::lower_bound(work_before.begin(), work_before.end(), target) -
                                    work_before.begin());
  }

  // After a pass: the seconds each thread spent on its range. A thread's speed is its share over
  // its time; the new shares go halfway towards the ones that would have made the times equal,
  // and stay within half and one and a half of the equal share (exactly so for two threads; with
  // more, the renormalisation can move them a little past), so that one disturbed pass (the
  // system taking a CPU for a moment) cannot swing the split. A pass in which a thread recorded
  // no time teaches nothing.
  void record(const std::vector<double>& seconds) {
    if (seconds.size() != share_.size() || share_.size() < 2) return;
    std::vector<double> speed(share_.size());
    double total = 0;
    for (std::size_t t = 0; t < share_.size(); ++t) {
      if (!(seconds[t] > 0)) return;
      speed[t] = share_[t] / seconds[t];
      total += speed[t];
    }
    const double equal = 1.0 / static_cast<double>(share_.size());
    double sum = 0;
    for (std::size_t t = 0; t < share_.size(); ++t) {
      share_[t] = std::clamp(0.5 * (share_[t] + speed[t] / total), 0.5 * equal, 1.5 * equal);
      sum += share_[t];
    }
    for (double& s : share_) s /= sum;
    accumulate();
  }

  const std::vector<double>& shares() const { return share_; }

 private:
  void accumulate() {
    cumulative_.assign(share_.size() + 1, 0.0);
    for (std::size_t t = 0; t < share_.size(); ++t) cumulative_[t + 1] = cumulative_[t] + share_[t];
  }

  std::vector<double> share_, cumulative_;
};

}  // namespace sloshwing::fuel_sph
