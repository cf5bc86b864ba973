// lap_clock.h — wall and process CPU milliseconds between laps, for the step timings of
// `pbrview render --stage-times` and the IBL bake (bench raster). The CPU time is the whole
// process's, every thread included (llvmpipe's): on a shared machine it moves far less than the
// wall time does.
#pragma once

#include <sys/resource.h>

#include <chrono>

namespace pbr {

struct LapTime {
    double wallMs = 0.0, cpuMs = 0.0;
};

// User + system time of the process so far (getrusage, all threads).
inline double processCpuMs() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    auto ms = [](timeval t) {
        return 1e3 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_usec);
    };
    return ms(usage.ru_utime) + ms(usage.ru_stime);
}

class LapClock {
  public:
    // The time since construction or the previous lap.
    LapTime lap() {
        Clock::time_point now = Clock::now();
        double cpu = processCpuMs();
        LapTime time{std::chrono::duration<double, std::milli>(now - last_).count(),
                     cpu - lastCpu_};
        last_ = now;
        lastCpu_ = cpu;
        return time;
    }

  private:
    using Clock = std::chrono::steady_clock;
    Clock::time_point last_ = Clock::now();
    double lastCpu_ = processCpuMs();
};

}  // namespace pbr
