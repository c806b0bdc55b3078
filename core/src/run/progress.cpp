#include "run/progress.hpp"

#include <spdlog/spdlog.h>

#include <unistd.h>
#include <cstdio>

namespace sloshwing {

std::string format_duration(double seconds) {
  if (!(seconds >= 0) || seconds > 1e8) return "?";
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
  return buffer;
}

Progress::Progress(long first_step, long last_step, bool enabled)
    : first_(first_step),
      last_(last_step),
      enabled_(enabled),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(Clock::now()),
      last_draw_(start_) {}

void Progress::update(long step, double t, int iterations) {
  ++steps_;
  iterations_sum_ += iterations;
  if (!enabled_) return;
  const auto now = Clock::now();
  const double since_draw = std::chrono::duration<double>(now - last_draw_).count();
  const bool last = step >= last_;
  // A terminal is redrawn 5 times a second; a log gets a line every 10 s.
  if (!last && since_draw < (terminal_ ? 0.2 : 10.0)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = double(step - first_) / double(std::max(1L, last_ - first_));
  const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : -1;
  const double mean_iterations = double(iterations_sum_) / double(steps_);
  if (terminal_) {
    const int width = 30, filled = static_cast<int>(fraction * width);
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r[%s] %3.0f%% step %ld/%ld t=%.4g s  %.1f it/step  ETA %s   ", bar.c_str(), 100 * fraction,
                 step, last_, t, mean_iterations, format_duration(eta).c_str());
    std::fflush(stderr);
    drawn_ = true;
  } else {
    spdlog::info("step {}/{} ({:.0f}%), t = {:.6g} s, {:.1f} iterations/step, elapsed {}, ETA {}", step, last_,
                 100 * fraction, t, mean_iterations, format_duration(elapsed), format_duration(eta));
  }
}

void Progress::finish() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace sloshwing
