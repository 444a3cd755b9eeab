#pragma once
// Two sets of plain columns (one vector per field, aligned with the neighbour list: TableColumns'
// lookup indices; the fields the lanes read are BlockColumns) swapped, or a run of their slots
// copied, when a rebuild carries pairs over.
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace madem::dem {

/// Every column in `mine` swapped with the same column in `theirs`.
template <class T, std::size_t N>
void swap_columns(const std::array<std::vector<T>*, N>& mine, const std::array<std::vector<T>*, N>& theirs) {
  for (std::size_t k = 0; k < N; ++k) mine[k]->swap(*theirs[k]);
}

/// Slots [to, to + n) of every column in `mine` take [at, at + n) of the same column in `theirs`.
template <class T, std::size_t N>
void copy_column_run(const std::array<std::vector<T>*, N>& mine, const std::array<std::vector<T>*, N>& theirs,
                     std::size_t to, std::size_t at, std::size_t n) {
  for (std::size_t k = 0; k < N; ++k)
    std::copy_n(theirs[k]->begin() + static_cast<std::ptrdiff_t>(at), n, mine[k]->begin() + static_cast<std::ptrdiff_t>(to));
}

}  // namespace madem::dem
