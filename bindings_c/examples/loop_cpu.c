/* The host's loop of issue 20's Python target, in C: a scenario advanced in 1 s host steps,
 * reading every body's state once per step (mast_body_states), and the CPU time it took.
 * bindings_c/python/bench_loop.py is the same loop in Python; their ratio is the target
 * (Python at most 2x C). Measure on a quiet machine.
 * usage: mast_loop_cpu SCENARIO [REPEATS] */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "mast/mast.h"

int main(int argc, char** argv) {
  char err[4096];
  const char* path = argc > 1 ? argv[1] : "scenarios/vega_ssms.json";
  int repeats = argc > 2 ? atoi(argv[2]) : 3, r;
  double best = 1e30, checksum = 0.0;
  for (r = 0; r < repeats; ++r) {
    mast_sim* sim = NULL;
    int32_t n = 0;
    double t_end = 0.0, *rows;
    long k;
    clock_t c0;
    if (mast_create_from_file(path, &sim, err, sizeof err) != MAST_OK) {
      fprintf(stderr, "%s", err);
      return 2;
    }
    mast_body_count(sim, &n);
    mast_end_time(sim, &t_end);
    rows = (double*)malloc(sizeof(double) * (size_t)n * MAST_STATE_COLUMNS);
    c0 = clock();
    for (k = 1; (double)k <= t_end; ++k) {
      if (mast_advance_to(sim, (double)k) != MAST_OK || mast_body_states(sim, n, rows) != MAST_OK) {
        fprintf(stderr, "%s\n", mast_errmsg(sim));
        return 1;
      }
      checksum += rows[MAST_STATE_POS_ECI_M];
    }
    {
      const double cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
      if (cpu < best) best = cpu;
    }
    free(rows);
    mast_destroy(sim);
  }
  printf("C loop: 1 s host steps, mast_body_states each step: %.3f s CPU (best of %d; checksum "
         "%.6e)\n", best, repeats, checksum);
  return 0;
}
