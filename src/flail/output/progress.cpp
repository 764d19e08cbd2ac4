#include "flail/output/progress.hpp"

#include <cmath>

#include <fmt/format.h>
#include <unistd.h>

namespace flail::io {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60) return fmt::format("{:.0f}s", s);
  if (s < 3600) return fmt::format("{:.0f}m{:02.0f}s", std::floor(s / 60), std::fmod(s, 60));
  return fmt::format("{:.0f}h{:02.0f}m", std::floor(s / 3600), std::floor(std::fmod(s, 3600) / 60));
}

Progress::Progress(double end_time, double interval, double start_time, std::FILE* out)
    : end_time_(end_time),
      start_time_(start_time),
      interval_(interval),
      out_(out),
      terminal_(::isatty(::fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::update(double t, std::size_t contacts) {
  const auto now = std::chrono::steady_clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (since_last < (terminal_ ? 0.2 : interval_)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = end_time_ > 0 ? std::min(1.0, t / end_time_) : 1.0;
  // Time left from the rate of this session (a resumed run started at start_time_).
  const double done = end_time_ > start_time_ ? (t - start_time_) / (end_time_ - start_time_) : 1.0;
  const double left = time_left(elapsed, done);
  if (terminal_) {
    const int width = 30;
    const int filled = static_cast<int>(fraction * width);
    fmt::print(out_, "\r[{}{}] {:5.1f}%  t = {:.4g} s  contacts {}  elapsed {}  left {}   ", std::string(static_cast<std::size_t>(filled), '#'),
               std::string(static_cast<std::size_t>(width - filled), ' '), 100 * fraction, t, contacts, format_duration(elapsed),
               format_duration(left));
  } else {
    fmt::print(out_, "progress {:5.1f}%  t = {:.4g} s  contacts {}  elapsed {}  left {}\n", 100 * fraction, t, contacts, format_duration(elapsed),
               format_duration(left));
  }
  std::fflush(out_);
}

void Progress::finish(double t) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (terminal_) fmt::print(out_, "\r{:100}\r", "");
  fmt::print(out_, "done: t = {:.4g} s in {}\n", t, format_duration(elapsed));
  std::fflush(out_);
}

}  // namespace flail::io
