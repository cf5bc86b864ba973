// progress.h — a one-line progress bar on stderr for long renders: samples done, elapsed, ETA.
#pragma once

#include <chrono>

namespace pbr::trace {

class ProgressBar {
  public:
    // enabled = false makes every call a no-op (tests, pipes).
    // timeLimitSeconds > 0 caps the ETA at the time the render is allowed to take.
    ProgressBar(bool enabled, int total, double timeLimitSeconds = 0.0);
    void update(int done);
    void finish(int done);

    // True when stderr is a terminal (the default of `pbrview trace`; --progress forces it).
    static bool stderrIsTerminal();

  private:
    bool enabled_;
    int total_;
    double timeLimit_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace pbr::trace
