// madem-layout-probe: how fast one thread reads per-pair columns from memory in the pair loop's
// layout, against other layouts of the same bytes (issue 22: the rows from 16 000 particles up).
//
// The engine keeps per-pair fields in blocks of PairBlock::capacity = 128 slots, each field of a
// block contiguous (BlockColumns: field f of slot s at block·128·F + f·128 + s), and its lane
// kernels read a block slot by slot, eight slots at a time, every field at once: the table lanes
// read 29 of the 30 table columns, so F interleaved streams of 16 cache lines per block. Here the
// same sum over the same F columns of n pairs is read
//   - in order (one stream: what the memory gives one thread),
//   - in blocks of 128, 16 and 8 slots (at 8, field f of eight slots is one cache line and a
//     block's F lines follow each other: one stream again),
//   - in blocks of 128 with the next block's lines prefetched into L1 as the block is read, one
//     line of each field per eight slots (whether a prefetch can stand in for the layout).
// Rounds alternate the layouts; the table gives the median of each in GB/s (the array is far
// larger than the caches: ≈ 394 560 pairs × 30 fields, the 64 000-particle row's 95 MB; with F
// fields given as the second argument, as many pairs as fill the same bytes).
// Usage: madem-layout-probe [rounds = 9] [fields = 30 | 16 | 8 | 4]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

std::size_t fields = 30;  // (argument 2: 30, 16, 8 or 4)

// Σ over every slot and field of columns laid out in blocks of `block` slots; eight slots at a
// time, every field with its own load instructions (the loop over the F fields unrolled, as the
// lane kernels have one load per field). With `prefetch`, the next block's lines are asked for
// into L1 while this one is read: slots [s, s + 8) of every field.
template <std::size_t F>
double sum_blocked(const std::vector<double>& a, std::size_t n, std::size_t block, bool prefetch) {
  double acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (std::size_t first = 0; first < n; first += block) {
    const double* base = a.data() + first * F;
    const double* next = first + block < n ? base + block * F : nullptr;
    for (std::size_t s = 0; s < block; s += 8) {
      if (prefetch && next) {
#pragma GCC unroll 64
        for (std::size_t f = 0; f < F; ++f) __builtin_prefetch(next + f * block + s, 0, 3);
      }
#pragma GCC unroll 64
      for (std::size_t f = 0; f < F; ++f)
        for (std::size_t l = 0; l < 8; ++l) acc[l] += base[f * block + s + l];
    }
  }
  double r = 0;
  for (double x : acc) r += x;
  return r;
}
double sum_blocked(const std::vector<double>& a, std::size_t n, std::size_t block, bool prefetch) {
  switch (fields) {
    case 30: return sum_blocked<30>(a, n, block, prefetch);
    case 16: return sum_blocked<16>(a, n, block, prefetch);
    case 8: return sum_blocked<8>(a, n, block, prefetch);
    default: return sum_blocked<4>(a, n, block, prefetch);
  }
}

double sum_in_order(const std::vector<double>& a) {
  double acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < a.size(); i += 8)
    for (std::size_t l = 0; l < 8; ++l) acc[l] += a[i + l];
  double r = 0;
  for (double x : acc) r += x;
  return r;
}

template <class F>
double seconds(F&& f, double& check) {
  const auto t0 = std::chrono::steady_clock::now();
  check = f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 9;
  if (argc > 2) {
    const int f = std::atoi(argv[2]);
    if (f != 30 && f != 16 && f != 8 && f != 4) {
      std::fprintf(stderr, "layout probe: fields must be 30, 16, 8 or 4\n");
      return 2;
    }
    fields = static_cast<std::size_t>(f);
  }
  const std::size_t n = 394560 * 30 / fields / 128 * 128;  // (whole blocks; the same bytes for any F)
  std::vector<double> a(n * fields);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = 1e-9 * static_cast<double>(i % 1000);
  const double gigabytes = static_cast<double>(a.size() * sizeof(double)) / 1e9;
  struct Layout {
    std::string name;
    std::size_t block;
    bool prefetch;
    std::vector<double> rate;
  };
  std::vector<Layout> layouts = {{"in order (one stream)", 0, false, {}},
                                 {"blocks of 128 slots (the engine's)", 128, false, {}},
                                 {"blocks of 16 slots", 16, false, {}},
                                 {"blocks of 8 slots", 8, false, {}},
                                 {"blocks of 128, next block prefetched", 128, true, {}}};
  double reference = 0.0;
  (void)seconds([&] { return sum_in_order(a); }, reference);  // (the pages touched once before timing)
  for (int r = 0; r < rounds; ++r)
    for (Layout& l : layouts) {
      double check = 0.0;
      const double t = l.block == 0 ? seconds([&] { return sum_in_order(a); }, check)
                                    : seconds([&] { return sum_blocked(a, n, l.block, l.prefetch); }, check);
      if (check != reference && std::abs(check - reference) > 1e-9 * std::abs(reference)) {
        std::fprintf(stderr, "layout probe: '%s' summed %.17g, not %.17g\n", l.name.c_str(), check, reference);
        return 1;
      }
      l.rate.push_back(gigabytes / t);
    }
  std::printf("| layout (%zu pairs x %zu fields, %.0f MB, 1 thread) | GB/s, median of %d rounds | min | max | / in order |\n",
              n, fields, 1e3 * gigabytes, rounds);
  std::printf("|---|---|---|---|---|\n");
  double in_order = 0.0;
  for (Layout& l : layouts) {
    std::vector<double> v = l.rate;
    std::sort(v.begin(), v.end());
    const double median = v[v.size() / 2];
    if (l.block == 0) in_order = median;
    std::printf("| %s | %.2f | %.2f | %.2f | %.2f |\n", l.name.c_str(), median, v.front(), v.back(), median / in_order);
  }
  return 0;
}
