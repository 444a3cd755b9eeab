#pragma once
// OpenMP helpers shared by the engine and the neighbour list.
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

}  // namespace madem::dem
