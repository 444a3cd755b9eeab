#pragma once
// Per-pair fields aligned with the neighbour list as an array of structures of arrays (CabanaMD's
// AoSoA): the slots in blocks of `block` (the pair loop's PairBlock::capacity), each block's
// fields one after another, each field's `block` values contiguous. A pass over a block's slots
// that reads many fields reads one contiguous region: with one vector per field (a region per
// field, 25 at once in the table lanes) the same bytes came at 31–66 GB/s, as blocks at 40–98
// (bench/RESULTS.md 2026-12-24 "blocks"). A field's values are followed by one cache line of
// padding: fields 4 kB apart would make a store to one and a load from another at the same slot
// look dependent to the core (4K aliasing; the pair state's booking pass stores and loads its
// fields slot by slot). Storage 64-byte aligned; new slots are zeros.
#include <algorithm>
#include <cstddef>
#include <new>
#include <vector>

namespace madem::dem {

/// A std::allocator that aligns to 64 bytes (a cache line, an AVX-512 vector).
template <class T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{64})); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t{64}); }
  template <class U>
  bool operator==(const CacheLineAllocator<U>&) const { return true; }
  template <class U>
  bool operator!=(const CacheLineAllocator<U>&) const { return false; }
};

template <int Fields, class T = double, std::size_t Block = 128>
class BlockColumns {
 public:
  static constexpr std::size_t block = Block;
  static constexpr std::size_t stride = Block + 64 / sizeof(T);  // a field's values and their padding
  std::size_t size() const { return n_; }
  /// n slots; slots [size(), n) zeros (also where a shrink left old values in a block).
  void resize(std::size_t n) {
    const std::size_t kept = std::min(n, n_);
    data_.resize((n + Block - 1) / Block * Fields * stride, T{});
    for (std::size_t q = kept; q < std::min(n, capacity_); ++q)
      for (int f = 0; f < Fields; ++f) at(f, q) = T{};
    n_ = n;
    capacity_ = data_.size() / (Fields * stride) * Block;
  }
  void swap(BlockColumns& o) {
    data_.swap(o.data_);
    std::swap(n_, o.n_);
    std::swap(capacity_, o.capacity_);
  }
  /// Field f of slot q; the slots after it up to the end of q's block follow it.
  T* field(int f, std::size_t q) { return data_.data() + offset(f, q); }
  const T* field(int f, std::size_t q) const { return data_.data() + offset(f, q); }
  T& at(int f, std::size_t q) { return *field(f, q); }
  const T& at(int f, std::size_t q) const { return *field(f, q); }
  /// Slots [to, to + n) take every field of `from`'s [at, at + n), in runs within blocks.
  void copy_run(std::size_t to, const BlockColumns& from, std::size_t at, std::size_t n) {
    while (n > 0) {
      const std::size_t run = std::min({n, Block - to % Block, Block - at % Block});
      for (int f = 0; f < Fields; ++f) std::copy_n(from.field(f, at), run, field(f, to));
      to += run;
      at += run;
      n -= run;
    }
  }

 private:
  static std::size_t offset(int f, std::size_t q) {
    return (q / Block * Fields + static_cast<std::size_t>(f)) * stride + q % Block;
  }
  std::vector<T, CacheLineAllocator<T>> data_;
  std::size_t n_ = 0, capacity_ = 0;  // capacity_: the slots data_ holds
};

}  // namespace madem::dem
