#include "app/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace soilbin {

Progress::Progress(bool quiet) : quiet_(quiet), tty_(isatty(fileno(stderr)) != 0) {}

void Progress::update(const std::string& phase, std::uint64_t step, std::uint64_t budget, const std::string& extra,
                      bool bounded, bool finished) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  if (phase != phase_) {
    if (line_open_) std::fputc('\n', stderr);
    line_open_ = false;
    phase_ = phase;
    phase_start_ = now;
    last_print_ = now - std::chrono::hours(1);
    phase_first_step_ = step;
  }
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since < (tty_ ? 0.2 : 5.0) && !finished) return;
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - phase_start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(step - phase_first_step_) / elapsed : 0.0;
  const double eta = finished ? 0.0 : rate > 0 ? static_cast<double>(budget - step) / rate : 0.0;
  const double frac = finished ? 1.0 : budget ? static_cast<double>(step) / static_cast<double>(budget) : 1.0;
  char eta_text[48];
  std::snprintf(eta_text, sizeof eta_text, "%s%02d:%02d", bounded ? "<=" : "", static_cast<int>(eta) / 60,
                static_cast<int>(eta) % 60);
  if (tty_) {
    const int width = 30, filled = static_cast<int>(frac * width);
    std::fprintf(stderr, "\r%-9s [%-*s] %3.0f%% %8.0f steps/s ETA %s %s   ", phase.c_str(), width,
                 std::string(static_cast<std::size_t>(filled), '#').c_str(), 100 * frac, rate, eta_text, extra.c_str());
    line_open_ = true;
  } else {
    if (finished)
      std::fprintf(stderr, "%s: done after %llu steps, %.0f steps/s, %.1f s %s\n", phase.c_str(),
                   static_cast<unsigned long long>(step), rate, elapsed, extra.c_str());
    else
      std::fprintf(stderr, "%s: step %llu/%llu (%.0f%%), %.0f steps/s, ETA %s %s\n", phase.c_str(),
                   static_cast<unsigned long long>(step), static_cast<unsigned long long>(budget), 100 * frac, rate,
                   eta_text, extra.c_str());
  }
  std::fflush(stderr);
}

void Progress::done() {
  if (line_open_) std::fputc('\n', stderr);
  line_open_ = false;
  phase_.clear();
}

}  // namespace soilbin
