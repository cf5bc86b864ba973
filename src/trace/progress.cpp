#include "trace/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace pbr::trace {

namespace {
constexpr int kBarWidth = 30;
}

ProgressBar::ProgressBar(bool enabled, int total, double timeLimitSeconds)
    : enabled_(enabled),
      total_(total > 0 ? total : 1),
      timeLimit_(timeLimitSeconds),
      start_(std::chrono::steady_clock::now()) {}

bool ProgressBar::stderrIsTerminal() {
    return isatty(STDERR_FILENO) == 1;
}

void ProgressBar::update(int done) {
    if (!enabled_) return;
    double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    double fraction = double(done) / double(total_);
    if (fraction > 1.0) fraction = 1.0;
    int filled = int(fraction * kBarWidth);
    std::string bar(size_t(filled), '=');
    bar.resize(size_t(kBarWidth), ' ');
    double eta = done > 0 ? elapsed * (double(total_) / double(done) - 1.0) : 0.0;
    if (timeLimit_ > 0.0) eta = std::min(eta, std::max(timeLimit_ - elapsed, 0.0));
    // \r rewrites the line in place; the trailing spaces clear a longer previous line.
    std::fprintf(stderr, "\r[%s] %d/%d spp  %.1f s elapsed  ETA %.1f s   ", bar.c_str(), done,
                 total_, elapsed, eta > 0.0 ? eta : 0.0);
    std::fflush(stderr);
}

void ProgressBar::finish(int done) {
    if (!enabled_) return;
    update(done);
    std::fputc('\n', stderr);
}

}  // namespace pbr::trace
