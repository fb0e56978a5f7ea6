#include "core_latency.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

namespace bench {

double core_round_trip_ns() {
  if (std::thread::hardware_concurrency() < 2) return NAN;
  // Each trial ends after kTrips round trips or kTrialTime, whichever
  // comes first: where the other thread must wait for a busy core, a
  // round trip takes a time slice, and the measurement says so quickly.
  constexpr int kTrips = 100000, kTrials = 5;
  constexpr std::chrono::milliseconds kTrialTime{30};
  constexpr int kStop = -1;
  using Clock = std::chrono::steady_clock;
  std::vector<double> trials;
  for (int trial = 0; trial < kTrials; ++trial) {
    std::atomic<int> flag{0};
    std::thread answer([&] {
      for (int i = 0;; ++i) {
        int seen;
        while ((seen = flag.load(std::memory_order_acquire)) != 2 * i + 1)
          if (seen == kStop) return;
        flag.store(2 * i + 2, std::memory_order_release);
      }
    });
    const auto start = Clock::now();
    int trips = 0;
    for (; trips < kTrips; ++trips) {
      flag.store(2 * trips + 1, std::memory_order_release);
      while (flag.load(std::memory_order_acquire) != 2 * trips + 2) {
      }
      if ((trips & 1023) == 1023 && Clock::now() - start > kTrialTime) {
        ++trips;
        break;
      }
    }
    const std::chrono::duration<double, std::nano> took = Clock::now() - start;
    flag.store(kStop, std::memory_order_release);
    answer.join();
    trials.push_back(took.count() / trips);
  }
  std::nth_element(trials.begin(), trials.begin() + kTrials / 2, trials.end());
  return trials[kTrials / 2];
}

}  // namespace bench
