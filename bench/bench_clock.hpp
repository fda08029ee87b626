#pragma once
// The benches' clock: this process's CPU time (user + system, all threads), s.

#include <time.h>

namespace mast::bench {

inline double cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace mast::bench
