#pragma once
// Progress reporting: a carriage-return line with rate and ETA on a terminal, plain lines
// every `period_s` seconds otherwise (logs).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace madem::dem {

class Progress {
 public:
  /// `enabled` false: silent (--quiet).
  Progress(std::string stage, double total, bool enabled, double period_s = 10.0)
      : stage_(std::move(stage)), total_(total), enabled_(enabled), tty_(enabled && isatty(fileno(stderr))),
        period_(period_s), start_(clock::now()), last_(start_) {}
  /// `done` in the same unit as total (e.g. ns); `extra` is appended to the line.
  void update(double done, const std::string& extra = "", bool force = false) {
    if (!enabled_) return;
    const auto now = clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (!force && since < (tty_ ? 0.5 : period_)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? done / elapsed : 0.0;
    const double eta = rate > 0 && total_ > done ? (total_ - done) / rate : 0.0;
    std::fprintf(stderr, "%s%s: %.4g / %.4g (%.1f%%), %.3g per s, elapsed %.0f s, ETA %.0f s %s%s", tty_ ? "\r" : "",
                 stage_.c_str(), done, total_, total_ > 0 ? 100.0 * done / total_ : 0.0, rate, elapsed, eta,
                 extra.c_str(), tty_ ? "   " : "\n");
    std::fflush(stderr);
  }
  void finish() {
    if (tty_) std::fprintf(stderr, "\n");
  }

 private:
  using clock = std::chrono::steady_clock;
  std::string stage_;
  double total_;
  bool enabled_, tty_;
  double period_;
  clock::time_point start_, last_;
};

}  // namespace madem::dem
