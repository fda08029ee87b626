/* Results do not depend on how a host cuts the run into calls (mast.h, issue 20 point 1 and
 * issue 16's AOCS clock): vega_ssms (an AOCS in lvlh_hold, 20 separations) advanced in host
 * steps of 0.1, 0.37, 1 and 7.3 s ends in the final states of one mast_advance_to, to 1e-9 m
 * and 1e-12 m/s (issue 16's target; bit for bit is the aim), with the same events and
 * separations. single_separation too: once its payload is free, every body is moved by gravity
 * alone and the run's steps go from one due pair check to the next (several coast steps), so a
 * host's call lands inside such a step. */
#include <math.h>

#include "c_test.h"

#define VEGA MAST_SOURCE_DIR "/scenarios/vega_ssms.json"
#define SINGLE MAST_SOURCE_DIR "/scenarios/single_separation.json"
#define MAX_BODIES 32

typedef struct outcome {
  int32_t bodies, events, separations;
  double t_s;
  double states[MAX_BODIES * MAST_STATE_COLUMNS];
  double sep_vel[MAX_BODIES][3];
  double last_event_t;
} outcome;

static void finish(mast_sim* sim, outcome* o) {
  int32_t k;
  memset(o, 0, sizeof *o);
  CHECK_STATUS(mast_time(sim, &o->t_s), MAST_OK);
  CHECK_STATUS(mast_body_count(sim, &o->bodies), MAST_OK);
  REQUIRE(o->bodies <= MAX_BODIES);
  CHECK_STATUS(mast_body_states(sim, o->bodies, o->states), MAST_OK);
  CHECK_STATUS(mast_event_count(sim, &o->events), MAST_OK);
  CHECK_STATUS(mast_separation_count(sim, &o->separations), MAST_OK);
  for (k = 0; k < o->separations && k < MAX_BODIES; ++k) {
    struct mast_separation s;
    CHECK_STATUS(mast_separation(sim, k, &s), MAST_OK);
    memcpy(o->sep_vel[k], s.rel_vel_eci_mps, sizeof o->sep_vel[k]);
  }
  if (o->events > 0) {
    struct mast_event e;
    CHECK_STATUS(mast_event(sim, o->events - 1, &e), MAST_OK);
    o->last_event_t = e.t_s;
  }
}

static outcome run(const char* path, double host_step_s) {
  char err[2048];
  mast_sim* sim = NULL;
  outcome o;
  double t_end = 0.0, t = 0.0;
  long k = 0;
  CHECK_STATUS(mast_create_from_file(path, &sim, err, sizeof err), MAST_OK);
  REQUIRE(sim != NULL);
  CHECK_STATUS(mast_end_time(sim, &t_end), MAST_OK);
  if (host_step_s <= 0.0) {
    CHECK_STATUS(mast_advance_to(sim, t_end), MAST_OK);
  } else {
    /* the host's clock: k * step (no accumulated sum), the last call at the end time */
    while (t < t_end) {
      ++k;
      t = (double)k * host_step_s;
      if (t > t_end) t = t_end;
      CHECK_STATUS(mast_advance_to(sim, t), MAST_OK);
      /* the host reads the states on its steps (a look ahead must not change the run) */
      if (k % 7 == 0) {
        struct mast_body_state s;
        CHECK_STATUS(mast_body_state(sim, 0, &s), MAST_OK);
      }
    }
  }
  finish(sim, &o);
  mast_destroy(sim);
  return o;
}

static void compare(const char* path) {
  const double steps[4] = {0.1, 0.37, 1.0, 7.3};
  outcome once, cut;
  int i, b, c;
  once = run(path, 0.0);
  REQUIRE(once.separations > 0);
  for (i = 0; i < 4; ++i) {
    double dpos = 0.0, dvel = 0.0, dsep = 0.0;
    int identical;
    cut = run(path, steps[i]);
    CHECK(cut.t_s == once.t_s);
    CHECK(cut.bodies == once.bodies);
    CHECK(cut.events == once.events);
    CHECK(cut.separations == once.separations);
    CHECK(cut.last_event_t == once.last_event_t);
    for (b = 0; b < once.bodies; ++b)
      for (c = 0; c < 3; ++c) {
        const double* x = once.states + MAST_STATE_COLUMNS * b;
        const double* y = cut.states + MAST_STATE_COLUMNS * b;
        dpos = fmax(dpos, fabs(x[MAST_STATE_POS_ECI_M + c] - y[MAST_STATE_POS_ECI_M + c]));
        dvel = fmax(dvel, fabs(x[MAST_STATE_VEL_ECI_MPS + c] - y[MAST_STATE_VEL_ECI_MPS + c]));
      }
    for (b = 0; b < once.separations; ++b)
      for (c = 0; c < 3; ++c) dsep = fmax(dsep, fabs(once.sep_vel[b][c] - cut.sep_vel[b][c]));
    identical = memcmp(once.states, cut.states, sizeof once.states) == 0;
    printf("%s, host steps of %.2f s: final states %s (max %.3g m, %.3g m/s), separation "
           "velocities max %.3g m/s apart\n",
           strrchr(path, '/') + 1, steps[i], identical ? "bit-identical" : "differ", dpos, dvel,
           dsep);
    CHECK(dpos <= 1e-9);
    CHECK(dvel <= 1e-12);
    CHECK(dsep <= 1e-12);
  }
}

int main(void) {
  compare(VEGA);
  compare(SINGLE);
  return c_test_done("host_steps_test");
}
