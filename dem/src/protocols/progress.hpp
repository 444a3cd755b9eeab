#pragma once
// Progress reporting: a carriage-return line with rate and ETA on a terminal, plain lines
// every `period_s` seconds otherwise (logs).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <utility>

namespace madem::dem {

class Progress {
 public:
  /// `enabled` false: silent (--quiet).
  Progress(std::string stage, double total, bool enabled, double period_s = 10.0)
      : stage_(std::move(stage)), total_(total), enabled_(enabled), tty_(enabled && isatty(fileno(stderr))),
        period_(period_s), start_(clock::now()), last_(start_) {}
  /// `done` in the same unit as total (e.g. ns; total <= 0: unknown); `extra` is appended.
  void update(double done, const std::string& extra = "", bool force = false) {
    if (!enabled_) return;
    const auto now = clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (!force && since < (tty_ ? 0.5 : period_)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? done / elapsed : 0.0;
    const double eta = rate > 0 && total_ > done ? (total_ - done) / rate : 0.0;
    char head[160];
    if (total_ <= 0.0)  // total unknown: amount and rate only
      std::snprintf(head, sizeof head, "%.4g, %.3g per s, elapsed %.0f s", done, rate, elapsed);
    else if (fraction_)  // done is a fraction of the whole run
      std::snprintf(head, sizeof head, "%.1f%%, elapsed %.0f s, ETA %.0f s", 100.0 * done, elapsed, eta);
    else
      std::snprintf(head, sizeof head, "%.4g / %.4g (%.1f%%), %.3g per s, elapsed %.0f s, ETA %.0f s", done, total_,
                    100.0 * done / total_, rate, elapsed, eta);
    std::fprintf(stderr, "%s%s: %s %s%s", tty_ ? "\r" : "", stage_.c_str(), head, extra.c_str(), tty_ ? "   " : "\n");
    std::fflush(stderr);
  }
  /// Progress as an estimated fraction of the whole run in [0, 1] (percent and ETA).
  static Progress fraction(std::string stage, bool enabled) {
    Progress p(std::move(stage), 1.0, enabled);
    p.fraction_ = true;
    return p;
  }
  double elapsed_s() const { return std::chrono::duration<double>(clock::now() - start_).count(); }
  void finish() {
    if (tty_) std::fprintf(stderr, "\n");
  }

 private:
  using clock = std::chrono::steady_clock;
  std::string stage_;
  double total_;
  bool enabled_, tty_, fraction_ = false;
  double period_;
  clock::time_point start_, last_;
};

}  // namespace madem::dem
