// SPDX-License-Identifier: MIT
#pragma once
// Peak RSS by stage and by map (LOAMAP_STAGE_PEAKS=1): where a pack's memory goes, at any size.
// Valgrind's massif cannot follow the windowed cell stage (CGAL's sweep needs rounding modes it
// does not emulate), so this reads the kernel's own high-water mark instead.

#include <string>
#include <vector>

namespace loamap::prep::peaks {

/** LOAMAP_STAGE_PEAKS=1 and /proc/self/clear_refs writable (Linux 4.0 and later). Off by
 *  default: each mark resets the high-water mark, which getrusage and /usr/bin/time report too,
 *  so with it on the run's peak is runMiB(), the largest of the marks. */
bool enabled();

/** The peak RSS since the previous mark (MiB), which it folds into the run's and every open
 *  Scope's; then gives the heap's free memory back to the system (glibc's malloc_trim, so the
 *  next interval starts from what is live, not from what an earlier stage left free) and
 *  resets the kernel's high-water mark to the current RSS. 0 when not enabled. */
double mark();

/** The largest peak of the run so far: every mark and the current high-water mark (MiB); the
 *  kernel's high-water mark when not enabled. */
double runMiB();

/** A closed stage's peak, as the pipeline's stage timers record them (in order). */
struct Stage {
    std::string name;
    double peakMiB = 0.0;
};
void addStage(std::string name, double peakMiB);
std::vector<Stage> stages();

/** A stage: the largest peak while it is open (marks inside it included). */
class Scope {
  public:
    Scope();
    ~Scope();
    Scope(const Scope &) = delete;
    Scope &operator=(const Scope &) = delete;
    /** The stage's peak (MiB) until now, closing the interval; 0 when not enabled. */
    double close();

  private:
    double mPeak = 0.0;
    bool mOpen = false;
};

} // namespace loamap::prep::peaks
