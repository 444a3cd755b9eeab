#pragma once
// OpenMP helpers shared by the engine and the neighbour list.
#include <cstddef>
#include <utility>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace madem::dem {

/// This thread's number and the team size (0 and 1 outside a parallel region or without OpenMP).
inline std::pair<int, int> thread_and_team() {
#ifdef _OPENMP
  return {omp_get_thread_num(), omp_get_num_threads()};
#else
  return {0, 1};
#endif
}

/// Loops over fewer items than this run on the calling thread: forking a team costs
/// microseconds, more than a thousand light iterations (kicks, list searches; engine.cpp).
inline constexpr std::ptrdiff_t light_parallel_min = 1024;

/// Where thread k's contiguous share of [0, n) starts when n_threads split it in thread order
/// (thread k holds [share_start(n, k, …), share_start(n, k + 1, …))).
template <class Index>
Index share_start(Index n, int k, int n_threads) {
  return n * static_cast<Index>(k) / static_cast<Index>(n_threads);
}

/// This thread's contiguous share [begin, end) of [0, n).
inline std::pair<std::size_t, std::size_t> thread_share(std::size_t n) {
  const auto [t, n_threads] = thread_and_team();
  return {share_start(n, t, n_threads), share_start(n, t + 1, n_threads)};
}

}  // namespace madem::dem
