/* Host-driven mode through the ABI: a host feeding the upper stage's trajectory of a normal
 * run gets the payloads of the normal run; the mode's errors. (The engine's test,
 * test/sim/host_driven_test.cpp, measures the accuracy and checks a Kepler orbit with spin.) */
#include <math.h>

#include "c_test.h"

#define SCENARIO MAST_SOURCE_DIR "/test/c_api/mc_small.json"
#define MAX_STEPS 20000
#define NB 3

static double dist3(const double* a, const double* b) {
  return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
              (a[2] - b[2]) * (a[2] - b[2]));
}

static struct mast_body_state us_states[MAX_STEPS];
static struct mast_body_state pl_states[MAX_STEPS][NB];
static double times[MAX_STEPS];

int main(void) {
  char err[1024];
  mast_sim *normal = NULL, *host = NULL, *plain = NULL;
  struct mast_create_options co;
  int32_t finished = 0, n = 0, on = -1, b, seps = 0;
  int k, steps = 0;
  double until = -1.0, worst_pos = 0.0, worst_vel = 0.0, t;
  struct mast_body_state s, bad;
  const double f[3] = {1.0, 0.0, 0.0};

  CHECK_STATUS(mast_create_from_file(SCENARIO, &normal, err, sizeof err), MAST_OK);
  REQUIRE(normal != NULL);
  CHECK_STATUS(mast_body_count(normal, &n), MAST_OK);
  REQUIRE(n == NB);
  while (!finished && steps < MAX_STEPS) {
    CHECK_STATUS(mast_step(normal, 1), MAST_OK);
    CHECK_STATUS(mast_time(normal, &times[steps]), MAST_OK);
    CHECK_STATUS(mast_body_state(normal, 0, &us_states[steps]), MAST_OK);
    for (b = 1; b < NB; ++b) CHECK_STATUS(mast_body_state(normal, b, &pl_states[steps][b]), MAST_OK);
    CHECK_STATUS(mast_finished(normal, &finished), MAST_OK);
    ++steps;
  }
  REQUIRE(finished);

  memset(&co, 0, sizeof co);
  co.struct_size = (uint32_t)sizeof co;
  co.flags = MAST_CREATE_HOST_DRIVEN;
  CHECK_STATUS(mast_create_from_file_ex(SCENARIO, &co, &host, err, sizeof err), MAST_OK);
  REQUIRE(host != NULL);
  CHECK_STATUS(mast_host_driven(host, &on, &until), MAST_OK);
  CHECK(on == 1 && until == 0.0);
  /* nothing prescribed yet: stepping does not move and says why (a distinct status, so that
   * `while (!finished) mast_step(sim, 1)` ends), advancing is out of range */
  CHECK_STATUS(mast_step(host, 1), MAST_HOST_STATE_NEEDED);
  CHECK(strstr(mast_errmsg(host), "mast_set_upper_stage_state") != NULL);
  CHECK_STATUS(mast_step(host, 0), MAST_OK);
  CHECK_STATUS(mast_time(host, &t), MAST_OK);
  CHECK(t == 0.0);
  CHECK_STATUS(mast_advance_to(host, 0.0), MAST_OK);
  CHECK_STATUS(mast_advance_to(host, 1.0), MAST_OUT_OF_RANGE);
  for (k = 0; k < steps; ++k) {
    CHECK_STATUS(mast_set_upper_stage_state(host, times[k], &us_states[k]), MAST_OK);
    CHECK_STATUS(mast_advance_to(host, times[k]), MAST_OK);
    for (b = 1; b < NB; ++b) {
      CHECK_STATUS(mast_body_state(host, b, &s), MAST_OK);
      if (dist3(s.pos_eci_m, pl_states[k][b].pos_eci_m) > worst_pos)
        worst_pos = dist3(s.pos_eci_m, pl_states[k][b].pos_eci_m);
      if (dist3(s.vel_eci_mps, pl_states[k][b].vel_eci_mps) > worst_vel)
        worst_vel = dist3(s.vel_eci_mps, pl_states[k][b].vel_eci_mps);
    }
  }
  printf("host-driven vs normal, payloads: %.3g m, %.3g m/s\n", worst_pos, worst_vel);
  /* at the end time: finished, and mast_step is a harmless MAST_OK */
  CHECK_STATUS(mast_finished(host, &finished), MAST_OK);
  CHECK(finished == 1);
  CHECK_STATUS(mast_step(host, 1), MAST_OK);
  /* the engine test's bound: 3 ulps of the orbit radius per 2 ms step, over the run */
  CHECK(worst_vel < 2e-6);
  CHECK(worst_pos < 1e-4);
  CHECK_STATUS(mast_separation_count(host, &seps), MAST_OK);
  CHECK(seps == 2);

  /* errors */
  CHECK_STATUS(mast_body_state(host, 0, &s), MAST_OK);
  CHECK_STATUS(mast_time(host, &t), MAST_OK);
  bad = s;
  bad.pos_eci_m[1] = NAN;
  CHECK_STATUS(mast_set_upper_stage_state(host, t + 1.0, &bad), MAST_INVALID_ARGUMENT);
  CHECK(strstr(mast_errmsg(host), "not finite") != NULL);
  bad = s;
  bad.rate_body_radps[2] = INFINITY;
  CHECK_STATUS(mast_set_upper_stage_state(host, t + 1.0, &bad), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_set_upper_stage_state(host, NAN, &s), MAST_INVALID_ARGUMENT);
  bad = s;
  bad.quat_body_to_eci_wxyz[0] *= 1.01;
  CHECK_STATUS(mast_set_upper_stage_state(host, t + 1.0, &bad), MAST_INVALID_ARGUMENT);
  CHECK(strstr(mast_errmsg(host), "norm") != NULL);
  CHECK_STATUS(mast_set_upper_stage_state(host, t - 1.0, &s), MAST_OUT_OF_RANGE);
  CHECK_STATUS(mast_set_upper_stage_state(host, t, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_set_upper_stage_state(NULL, t, &s), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_apply_host_force(host, 0, f, NULL), MAST_WRONG_MODE);
  CHECK_STATUS(mast_apply_host_force(host, 1, f, NULL), MAST_OK);
  CHECK_STATUS(mast_host_driven(host, NULL, NULL), MAST_INVALID_ARGUMENT);
  /* a jump at the current time is fine; reset keeps the mode */
  CHECK_STATUS(mast_set_upper_stage_state(host, t, &s), MAST_OK);
  CHECK_STATUS(mast_reset(host), MAST_OK);
  CHECK_STATUS(mast_host_driven(host, &on, &until), MAST_OK);
  CHECK(on == 1 && until == 0.0);

  /* outside host-driven mode */
  CHECK_STATUS(mast_create_from_file(SCENARIO, &plain, err, sizeof err), MAST_OK);
  CHECK_STATUS(mast_set_upper_stage_state(plain, 1.0, &s), MAST_WRONG_MODE);
  CHECK(strstr(mast_errmsg(plain), "host-driven") != NULL);
  CHECK_STATUS(mast_host_driven(plain, &on, NULL), MAST_OK);
  CHECK(on == 0);

  mast_destroy(plain);
  mast_destroy(host);
  mast_destroy(normal);
  return c_test_done("host_driven_test");
}
