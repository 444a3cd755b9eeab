// madem-core-latency: what the two cores of this (virtual) machine charge for sharing, so a
// benchmark run can state the period it ran in. Two threads pinned to CPUs 0 and 1 hand a
// cache line back and forth (a round trip = two transfers between the cores); then an empty
// OpenMP parallel region on two threads (fork and join). On the 2-vCPU VM of bench/RESULTS.md
// the round trip was 138 ns in periods where two threads ran 2.0x one thread, 340-430 ns where
// they ran 1.33-1.56x (independent processes on the two cores kept 2.0x in both).
#include <omp.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

namespace {

bool pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

// median round trip in ns over `rounds` batches of `n` hand-overs
double round_trip_ns(int rounds, int n) {
  std::vector<double> t;
  for (int r = 0; r < rounds; ++r) {
    alignas(64) std::atomic<int> flag{0};
    std::atomic<bool> pinned{true};
    std::thread other([&] {
      if (!pin(1)) pinned = false;
      for (int i = 0; i < n; ++i) {
        while (flag.load(std::memory_order_acquire) != 2 * i + 1) {}
        flag.store(2 * i + 2, std::memory_order_release);
      }
    });
    if (!pin(0)) pinned = false;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
      flag.store(2 * i + 1, std::memory_order_release);
      while (flag.load(std::memory_order_acquire) != 2 * i + 2) {}
    }
    const auto t1 = std::chrono::steady_clock::now();
    other.join();
    if (!pinned) return -1.0;
    t.push_back(std::chrono::duration<double>(t1 - t0).count() * 1e9 / n);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

double empty_region_us(int n) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < n; ++k) {
#pragma omp parallel num_threads(2)
    { asm volatile(""); }
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() * 1e6 / n;
}

}  // namespace

int main() {
  if (std::thread::hardware_concurrency() < 2) {
    std::printf("core latency: fewer than 2 CPUs\n");
    return 0;
  }
  const double region = empty_region_us(20000);  // (first: the round trip pins this thread, and
                                                // OpenMP's threads would inherit it)
  const double rt = round_trip_ns(5, 100000);
  if (rt < 0.0) {
    std::printf("core latency: cannot pin threads to CPUs 0 and 1\n");
    return 0;
  }
  std::printf("core latency: round trip of a cache line between CPUs 0 and 1 %.0f ns; empty 2-thread OpenMP region %.2f us\n",
              rt, region);
  return 0;
}
