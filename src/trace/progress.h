// progress.h — a one-line progress bar on stderr for long renders: samples done, elapsed, ETA.
#pragma once

#include <chrono>

namespace pbr::trace {

class ProgressBar {
public:
    // enabled = false makes every call a no-op (tests, pipes).
    ProgressBar(bool enabled, int total);
    void update(int done);
    void finish(int done);

    // True when stderr is a terminal (the default of `pbrview trace`; --progress forces it).
    static bool stderrIsTerminal();

private:
    bool enabled_;
    int total_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace pbr::trace
