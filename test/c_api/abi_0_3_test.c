/* What ABI 0.3.0 added (issue 20): all states in one call, the host load with its torque in
 * ECI axes, MAST_HOST_STATE_NEEDED in the middle of a host-driven run, force for a campaign
 * directory that holds a finished campaign, base_dir for JSON text that names files. */
#include <math.h>

#include "c_test.h"

#define MC_SCENARIO MAST_SOURCE_DIR "/test/c_api/mc_small.json"
#define VEGA MAST_SOURCE_DIR "/scenarios/vega_ssms.json"
#define MAX_BODIES 32

static int file_exists(const char* path) {
  FILE* f = fopen(path, "rb");
  if (f == NULL) return 0;
  fclose(f);
  return 1;
}

/* the body's attitude as a rotation of v (body -> ECI) */
static void rotate(const double q[4], const double v[3], double out[3]) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double m[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  int i;
  for (i = 0; i < 3; ++i) out[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
}

static void bulk_states(void) {
  char err[1024];
  mast_sim* sim = NULL;
  int32_t n = 0, i;
  static double rows[MAX_BODIES * MAST_STATE_COLUMNS];
  CHECK_STATUS(mast_create_from_file(DEMO_SCENARIO, &sim, err, sizeof err), MAST_OK);
  REQUIRE(sim != NULL);
  CHECK_STATUS(mast_body_count(sim, &n), MAST_OK);
  REQUIRE(n > 2 && n <= MAX_BODIES);
  /* mid-separation (the mini-satellite's springs at 1300 s) and in a coast */
  CHECK_STATUS(mast_advance_to(sim, 1300.02), MAST_OK);
  for (;;) {
    memset(rows, 0xff, sizeof rows);
    CHECK_STATUS(mast_body_states(sim, n, rows), MAST_OK);
    for (i = 0; i < n; ++i) {
      struct mast_body_state s;
      const double* r = rows + MAST_STATE_COLUMNS * i;
      CHECK_STATUS(mast_body_state(sim, i, &s), MAST_OK);
      /* the same bits, column by column */
      CHECK(memcmp(r + MAST_STATE_POS_ECI_M, s.pos_eci_m, sizeof s.pos_eci_m) == 0);
      CHECK(memcmp(r + MAST_STATE_VEL_ECI_MPS, s.vel_eci_mps, sizeof s.vel_eci_mps) == 0);
      CHECK(memcmp(r + MAST_STATE_QUAT_BODY_TO_ECI_WXYZ, s.quat_body_to_eci_wxyz,
                   sizeof s.quat_body_to_eci_wxyz) == 0);
      CHECK(memcmp(r + MAST_STATE_RATE_BODY_RADPS, s.rate_body_radps, sizeof s.rate_body_radps) == 0);
      CHECK(sizeof s == MAST_STATE_COLUMNS * sizeof(double));
    }
    {
      double t;
      CHECK_STATUS(mast_time(sim, &t), MAST_OK);
      if (t > 2000.0) break;
    }
    CHECK_STATUS(mast_advance_to(sim, 2500.0), MAST_OK);
  }
  /* fewer rows: only those are written */
  memset(rows, 0, sizeof rows);
  CHECK_STATUS(mast_body_states(sim, 1, rows), MAST_OK);
  CHECK(rows[MAST_STATE_POS_ECI_M] != 0.0 && rows[MAST_STATE_COLUMNS] == 0.0);
  CHECK_STATUS(mast_body_states(sim, 0, NULL), MAST_OK);
  CHECK_STATUS(mast_body_states(sim, n + 1, rows), MAST_OUT_OF_RANGE);
  CHECK(strstr(mast_errmsg(sim), "body count") != NULL);
  CHECK_STATUS(mast_body_states(sim, -1, rows), MAST_OUT_OF_RANGE);
  CHECK_STATUS(mast_body_states(sim, 1, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_body_states(NULL, 1, rows), MAST_INVALID_ARGUMENT);
  mast_destroy(sim);
}

/* a torque given in ECI axes is the body-axes torque rotated: two sims, one load each way */
static void host_load_eci(void) {
  char err[1024];
  mast_sim *a = NULL, *b = NULL;
  int32_t ff = -1, k;
  struct mast_body_state s, sa, sb;
  const double f[3] = {0.5, -0.25, 0.125};
  const double t_body[3] = {0.02, -0.01, 0.03};
  double t_eci[3], dq = 0.0, dw = 0.0, dv = 0.0, moved = 0.0;
  const double nan3[3] = {NAN, 0.0, 0.0};
  CHECK_STATUS(mast_create_from_file(DEMO_SCENARIO, &a, err, sizeof err), MAST_OK);
  CHECK_STATUS(mast_create_from_file(DEMO_SCENARIO, &b, err, sizeof err), MAST_OK);
  REQUIRE(a != NULL && b != NULL);
  CHECK_STATUS(mast_body_index(a, "free_flier_along_track", &ff), MAST_OK);
  CHECK_STATUS(mast_advance_to(a, 10.0), MAST_OK);
  CHECK_STATUS(mast_advance_to(b, 10.0), MAST_OK);
  CHECK_STATUS(mast_body_state(b, ff, &s), MAST_OK);
  rotate(s.quat_body_to_eci_wxyz, t_body, t_eci);
  for (k = 0; k < 20; ++k) {
    CHECK_STATUS(mast_apply_host_force(a, ff, f, t_body), MAST_OK);
    CHECK_STATUS(mast_body_state(b, ff, &s), MAST_OK);
    rotate(s.quat_body_to_eci_wxyz, t_body, t_eci);
    CHECK_STATUS(mast_apply_host_load_eci(b, ff, f, t_eci), MAST_OK);
    CHECK_STATUS(mast_step(a, 1), MAST_OK);
    CHECK_STATUS(mast_step(b, 1), MAST_OK);
  }
  CHECK_STATUS(mast_body_state(a, ff, &sa), MAST_OK);
  CHECK_STATUS(mast_body_state(b, ff, &sb), MAST_OK);
  for (k = 0; k < 3; ++k) {
    dv = fmax(dv, fabs(sa.vel_eci_mps[k] - sb.vel_eci_mps[k]));
    dw = fmax(dw, fabs(sa.rate_body_radps[k] - sb.rate_body_radps[k]));
    moved = fmax(moved, fabs(sa.rate_body_radps[k] - s.rate_body_radps[k]));
  }
  for (k = 0; k < 4; ++k) dq = fmax(dq, fabs(sa.quat_body_to_eci_wxyz[k] - sb.quat_body_to_eci_wxyz[k]));
  printf("host load: body-axes vs ECI torque: %.3g rad/s, %.3g (quat), %.3g m/s; the torque "
         "moved the rate by %.3g rad/s\n", dw, dq, dv, moved);
  /* rounding of one rotation and back per step; the torque itself changes the rate ~1e-5 */
  CHECK(moved > 1e-6);
  CHECK(dw < 1e-12 && dq < 1e-12 && dv < 1e-12);
  CHECK_STATUS(mast_apply_host_load_eci(b, ff, nan3, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_apply_host_load_eci(b, ff, NULL, nan3), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_apply_host_load_eci(b, 99, f, NULL), MAST_OUT_OF_RANGE);
  CHECK_STATUS(mast_apply_host_load_eci(NULL, ff, f, NULL), MAST_INVALID_ARGUMENT);
  mast_destroy(a);
  mast_destroy(b);
}

/* host-driven: a mast_step loop stops at the last prescribed time with its own status */
static void host_state_needed(void) {
  char err[1024];
  mast_sim* sim = NULL;
  struct mast_create_options co;
  struct mast_body_state s;
  mast_status st = MAST_OK;
  int32_t finished = 0, guard = 0;
  double t = 0.0, t_end = 0.0;
  memset(&co, 0, sizeof co);
  co.struct_size = (uint32_t)sizeof co;
  co.flags = MAST_CREATE_HOST_DRIVEN;
  CHECK_STATUS(mast_create_from_file_ex(MC_SCENARIO, &co, &sim, err, sizeof err), MAST_OK);
  REQUIRE(sim != NULL);
  CHECK_STATUS(mast_body_state(sim, 0, &s), MAST_OK);
  CHECK_STATUS(mast_set_upper_stage_state(sim, 2.5, &s), MAST_OK);
  while (!finished && guard < 100000) {
    st = mast_step(sim, 1);
    if (st != MAST_OK) break;
    CHECK_STATUS(mast_finished(sim, &finished), MAST_OK);
    ++guard;
  }
  CHECK_STATUS(st, MAST_HOST_STATE_NEEDED);
  CHECK_STATUS(mast_time(sim, &t), MAST_OK);
  CHECK(t == 2.5 && guard > 0);
  /* several steps asked, some taken: MAST_OK, stopped at the prescribed time */
  CHECK_STATUS(mast_set_upper_stage_state(sim, 3.0, &s), MAST_OK);
  CHECK_STATUS(mast_step(sim, 1000000), MAST_OK);
  CHECK_STATUS(mast_time(sim, &t), MAST_OK);
  CHECK(t == 3.0);
  CHECK_STATUS(mast_step(sim, 5), MAST_HOST_STATE_NEEDED);
  CHECK_STATUS(mast_end_time(sim, &t_end), MAST_OK);
  CHECK(t_end > 3.0);
  mast_destroy(sim);
}

static void campaign_force(void) {
  char err[2048];
  struct mast_mc_options o;
  struct mast_mc_result res;
  int rc = system("rm -rf abi03_mc_out");
  CHECK(rc == 0);
  memset(&o, 0, sizeof o);
  o.struct_size = (uint32_t)sizeof o;
  o.workers = 1;
  o.runs = 2;
  o.seed = 5;
  o.out_dir = "abi03_mc_out";
  o.flags = MAST_MC_THREADS;
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, &res, err, sizeof err), MAST_OK);
  CHECK(res.runs_done == 2 && file_exists("abi03_mc_out/mc_summary.json"));
  /* again with resume = 0: refused as `mast mc` refuses it, the outputs untouched */
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, &res, err, sizeof err), MAST_IO_ERROR);
  printf("second campaign in one directory: %s\n", err);
  CHECK(strstr(err, "previous campaign") != NULL && strstr(err, "runs.csv") != NULL &&
        strstr(err, "force") != NULL);
  CHECK(file_exists("abi03_mc_out/mc_summary.json"));
  /* resume and force exclude each other; force is 0 or 1 */
  o.force = 1;
  o.resume = 1;
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, &res, err, sizeof err), MAST_INVALID_ARGUMENT);
  o.resume = 0;
  o.force = 2;
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, &res, err, sizeof err), MAST_INVALID_ARGUMENT);
  /* force replaces them: a campaign of 3 runs now */
  o.force = 1;
  o.runs = 3;
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, &res, err, sizeof err), MAST_OK);
  CHECK(res.runs_done == 3 && res.runs_total == 3);
  /* a 0.2.0 struct (56 bytes, before flags, force and base_dir) still refuses */
  o.struct_size = 56;
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, &res, err, sizeof err), MAST_IO_ERROR);
}

static void base_dir(void) {
  char err[2048];
  char* text = c_test_read_file(VEGA);
  mast_sim *a = NULL, *b = NULL;
  struct mast_create_options co;
  struct mast_mc_options o;
  struct mast_body_state sa, sb;
  REQUIRE(text != NULL);
  /* from the working directory (the build directory): the AOCS file is not there, and the
   * message says where it looked */
  CHECK_STATUS(mast_create_from_json(text, &a, err, sizeof err), MAST_INVALID_SCENARIO);
  printf("JSON text naming a file, no base_dir: %s", err);
  CHECK(strstr(err, "/aocs/file") != NULL && strstr(err, "vega_ssms_aocs.json") != NULL &&
        strstr(err, "looked at /") != NULL);
  memset(&co, 0, sizeof co);
  co.struct_size = (uint32_t)sizeof co;
  co.base_dir = MAST_SOURCE_DIR "/scenarios";
  CHECK_STATUS(mast_create_from_json_ex(text, &co, &a, err, sizeof err), MAST_OK);
  CHECK_STATUS(mast_create_from_file(VEGA, &b, err, sizeof err), MAST_OK);
  REQUIRE(a != NULL && b != NULL);
  CHECK_STATUS(mast_advance_to(a, 300.0), MAST_OK);
  CHECK_STATUS(mast_advance_to(b, 300.0), MAST_OK);
  CHECK_STATUS(mast_body_state(a, 0, &sa), MAST_OK);
  CHECK_STATUS(mast_body_state(b, 0, &sb), MAST_OK);
  CHECK(memcmp(&sa, &sb, sizeof sa) == 0);
  /* a file's base_dir replaces its folder: elsewhere, the AOCS file is not found */
  co.base_dir = MAST_SOURCE_DIR "/test";
  mast_destroy(b);
  b = NULL;
  CHECK_STATUS(mast_create_from_file_ex(VEGA, &co, &b, err, sizeof err), MAST_INVALID_SCENARIO);
  CHECK(strstr(err, MAST_SOURCE_DIR "/test/vega_ssms_aocs.json") != NULL);
  /* the batch call, JSON text: without base_dir refused, naming the path; with it, it runs */
  CHECK(system("rm -rf abi03_mc_vega") == 0);
  memset(&o, 0, sizeof o);
  o.struct_size = (uint32_t)sizeof o;
  o.workers = 1;
  o.runs = 1;
  o.seed = 1;
  o.out_dir = "abi03_mc_vega";
  o.flags = MAST_MC_THREADS;
  CHECK_STATUS(mast_mc_run_json(text, &o, NULL, err, sizeof err), MAST_INVALID_SCENARIO);
  CHECK(strstr(err, "looked at /") != NULL);
  o.base_dir = MAST_SOURCE_DIR "/scenarios";
  CHECK_STATUS(mast_mc_run_json(text, &o, NULL, err, sizeof err), MAST_OK);
  CHECK(file_exists("abi03_mc_vega/mc_summary.json"));
  mast_destroy(a);
  mast_destroy(b);
  free(text);
}

int main(void) {
  bulk_states();
  host_load_eci();
  host_state_needed();
  campaign_force();
  base_dir();
  return c_test_done("abi_0_3_test");
}
