/* An example host written only against mast.h: loads a scenario, steps to the end, prints the
 * separations (from the events) and the minimum clearance (from the pairs). With a seed and a
 * run index it runs that Monte Carlo draw (run K of `mast mc scenario --seed S`) and prints
 * its dispersed values first.
 * usage: mast_host scenario.json [seed run] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mast/mast.h"

static int check(mast_sim* sim, mast_status st, const char* what) {
  if (st == MAST_OK) return 0;
  fprintf(stderr, "mast_host: %s: %s: %s\n", what, mast_status_name(st), mast_errmsg(sim));
  return 1;
}

int main(int argc, char** argv) {
  char err[4096];
  mast_sim* sim = NULL;
  mast_status st;
  int32_t finished = 0, n = 0, k;
  double t = 0.0, min_m = INFINITY, t_min_s = 0.0;
  int32_t min_a = -1, min_b = -1;
  struct mast_event ev;
  int32_t got = 0;

  struct mast_create_options opt;

  if (argc != 2 && argc != 4) {
    fprintf(stderr, "usage: %s scenario.json [seed run]\n", argv[0]);
    return 2;
  }
  memset(&opt, 0, sizeof opt);
  opt.struct_size = (uint32_t)sizeof opt;
  if (argc == 4) {
    opt.flags = MAST_CREATE_DISPERSED;
    opt.seed = strtoull(argv[2], NULL, 10);
    opt.run = strtoll(argv[3], NULL, 10);
  }
  if (mast_version_number() != MAST_VERSION_NUMBER) {
    fprintf(stderr, "mast_host: header %d, library %d\n", MAST_VERSION_NUMBER,
            (int)mast_version_number());
    return 1;
  }
  st = mast_create_from_file_ex(argv[1], &opt, &sim, err, sizeof err);
  if (st != MAST_OK) {
    fprintf(stderr, "mast_host: %s: %s\n%s", argv[1], mast_status_name(st), err);
    return 1;
  }
  printf("MAST %s: %s\n", mast_version_string(), argv[1]);
  if (argc == 4) {
    int32_t nd = 0, i;
    const char* name;
    double value;
    printf("Monte Carlo run %s of seed %s:\n", argv[3], argv[2]);
    if (check(sim, mast_dispersion_count(sim, &nd), "mast_dispersion_count")) nd = 0;
    for (i = 0; i < nd; ++i)
      if (!check(sim, mast_dispersion(sim, i, &name, &value), "mast_dispersion"))
        printf("  %-40s %.9g\n", name, value);
  }

  /* the host's loop: one step at a time, reading the new events as they come */
  while (!finished) {
    if (check(sim, mast_step(sim, 1), "mast_step")) break;
    for (;;) {
      if (check(sim, mast_next_event(sim, &ev, &got), "mast_next_event") || !got) break;
      if (ev.kind == MAST_EVENT_FREE_FLIGHT || ev.kind == MAST_EVENT_COLLISION) {
        const char *a = "?", *b = "-";
        mast_body_name(sim, ev.body, &a);
        if (ev.other >= 0) mast_body_name(sim, ev.other, &b);
        printf("  %10.4f s  %-12s %-14s %-14s %s\n", ev.t_s, ev.kind_name, a, b, ev.detail);
      }
    }
    mast_finished(sim, &finished);
  }
  mast_time(sim, &t);

  mast_pair_count(sim, &n);
  for (k = 0; k < n; ++k) {
    struct mast_pair p;
    if (check(sim, mast_pair(sim, k, &p), "mast_pair")) break;
    if (p.active && p.min_surface_m < min_m) {
      min_m = p.min_surface_m;
      t_min_s = p.t_min_surface_s;
      min_a = p.body_a;
      min_b = p.body_b;
    }
  }
  if (min_a >= 0) {
    const char *a = "?", *b = "?";
    mast_body_name(sim, min_a, &a);
    mast_body_name(sim, min_b, &b);
    printf("end at %.3f s; minimum clearance %.6f m between %s and %s at %.3f s\n", t, min_m, a,
           b, t_min_s);
  } else {
    printf("end at %.3f s; minimum clearance: no monitored pair\n", t);
  }
  mast_destroy(sim);
  return 0;
}
