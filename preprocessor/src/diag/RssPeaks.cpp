// SPDX-License-Identifier: MIT
#include "diag/RssPeaks.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <utility>
#include <vector>

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace loamap::prep::peaks {

namespace {

struct State {
    std::mutex mutex;
    double run = 0.0;
    std::vector<double *> open; // the open scopes' peaks, outermost first
    std::vector<Stage> stages;
};

State &state() {
    static State s;
    return s;
}

/** VmHWM of /proc/self/status, MiB; 0 when it cannot be read. */
double highWaterMiB() {
    std::FILE *f = std::fopen("/proc/self/status", "r");
    if (!f) return 0.0;
    char line[256];
    double kib = 0.0;
    while (std::fgets(line, sizeof line, f))
        if (std::strncmp(line, "VmHWM:", 6) == 0) {
            kib = std::strtod(line + 6, nullptr);
            break;
        }
    std::fclose(f);
    return kib / 1024.0;
}

bool resetHighWater() {
    std::FILE *f = std::fopen("/proc/self/clear_refs", "w");
    if (!f) return false;
    const bool ok = std::fputs("5", f) >= 0;
    return std::fclose(f) == 0 && ok;
}

} // namespace

bool enabled() {
    const char *e = std::getenv("LOAMAP_STAGE_PEAKS");
    if (!e || *e != '1') return false;
    static const bool writable = resetHighWater();
    return writable;
}

double mark() {
    if (!enabled()) return 0.0;
    State &s = state();
    const std::lock_guard lock(s.mutex);
    const double peak = highWaterMiB();
    s.run = std::max(s.run, peak);
    for (double *p : s.open)
        *p = std::max(*p, peak);
#ifdef __GLIBC__
    malloc_trim(0); // what was freed goes back, so the next interval starts from what is live
#endif
    resetHighWater();
    return peak;
}

double runMiB() {
    if (!enabled()) return highWaterMiB();
    State &s = state();
    const std::lock_guard lock(s.mutex);
    return std::max(s.run, highWaterMiB());
}

void addStage(std::string name, double peakMiB) {
    if (!enabled()) return;
    State &s = state();
    const std::lock_guard lock(s.mutex);
    s.stages.push_back({std::move(name), peakMiB});
}

std::vector<Stage> stages() {
    State &s = state();
    const std::lock_guard lock(s.mutex);
    return s.stages;
}

Scope::Scope() {
    if (!enabled()) return;
    mark(); // what came before belongs to the enclosing scopes
    State &s = state();
    const std::lock_guard lock(s.mutex);
    s.open.push_back(&mPeak);
    mOpen = true;
}

double Scope::close() {
    if (!mOpen) return mPeak;
    mark();
    State &s = state();
    const std::lock_guard lock(s.mutex);
    std::erase(s.open, &mPeak);
    mOpen = false;
    return mPeak;
}

Scope::~Scope() { close(); }

} // namespace loamap::prep::peaks
