#pragma once
// Progress with an estimate of the time left: a redrawn line on a terminal, plain periodic
// lines otherwise (logs, CI).
#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>

namespace flail::io {

class Progress {
 public:
  Progress(double end_time, double line_interval_s, double start_time = 0.0, std::FILE* out = stderr);
  void update(double sim_time, std::size_t contacts);
  void finish(double sim_time);

 private:
  double end_time_;
  double start_time_;
  double interval_;
  std::FILE* out_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_;
};

std::string format_duration(double seconds);

// Time left at the pace so far: `elapsed` seconds of wall time did the fraction `done` of the
// work; -1 (format_duration: "?") before anything is done. The one estimate of every progress
// line (Progress, the runs under way of `flail calibrate`).
inline double time_left(double elapsed, double done) { return done > 0.0 ? elapsed * (done < 1.0 ? 1.0 - done : 0.0) / done : -1.0; }

// Where one run stands, written by the thread that runs it and read by another (the progress
// lines of `flail calibrate`, which runs several at once and prints for each). `end` is the
// run's simulated length, an upper bound where the run ends when the specimen is at rest;
// `stage` a string literal ("settle", "lift", "rest", ...); `simulations` counts the
// simulations a run has started (an incline bisection runs several).
struct RunProgress {
  std::atomic<double> time{0.0};  // s, simulated
  std::atomic<double> end{0.0};  // s
  std::atomic<const char*> stage{""};
  std::atomic<int> simulations{0};
  void started(double end_time, const char* what = "") {
    simulations.fetch_add(1, std::memory_order_relaxed);
    time.store(0.0, std::memory_order_relaxed);
    end.store(end_time, std::memory_order_relaxed);
    stage.store(what, std::memory_order_relaxed);
  }
  void reset() {
    simulations.store(0, std::memory_order_relaxed);
    time.store(0.0, std::memory_order_relaxed);
    end.store(0.0, std::memory_order_relaxed);
    stage.store("", std::memory_order_relaxed);
  }
  void at(double t) { time.store(t, std::memory_order_relaxed); }
  void at(double t, const char* what) {
    time.store(t, std::memory_order_relaxed);
    stage.store(what, std::memory_order_relaxed);
  }
};
// Reports to a progress pointer that may be null (the simulated time, and the stage where the
// rig has stages).
inline void report(RunProgress* p, double t) {
  if (p) p->at(t);
}
inline void report(RunProgress* p, double t, const char* stage) {
  if (p) p->at(t, stage);
}

}  // namespace flail::io
