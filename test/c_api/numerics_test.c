/* Hostile numbers through the C ABI (issue 19, defects 1 and 2): an end time ODE cannot step,
 * an absurd drag, a huge host force on a body hosted in ODE, and bodies that fall through the
 * Earth. Each gives a status and a message naming the body or the JSON path: never SIGABRT
 * (a NaN inside dWorldStep aborted the process), never a run that flies through the ground. */
#include <math.h>

#include "c_test.h"

/* text with the first occurrence of `from` replaced by `to` (malloc'd); REQUIREs a match */
static char* replaced(const char* text, const char* from, const char* to) {
  const char* at = strstr(text, from);
  size_t head, n;
  char* out;
  REQUIRE(at != NULL);
  head = (size_t)(at - text);
  n = strlen(text) - strlen(from) + strlen(to);
  out = (char*)malloc(n + 1);
  REQUIRE(out != NULL);
  memcpy(out, text, head);
  strcpy(out + head, to);
  strcat(out, at + strlen(from));
  return out;
}

int main(void) {
  char err[1024];
  mast_sim* sim = NULL;
  char* base = c_test_read_file(MAST_SOURCE_DIR "/test/c_api/mc_small.json");
  char* text;
  char* text2;
  double t = 0.0;
  REQUIRE(base != NULL);

  /* an end time of 1e-200 s sent a step of 1e-200 s into ODE: refused at load, naming the path */
  text = replaced(base, "\"t_end_s\": 60", "\"t_end_s\": 1e-200");
  CHECK_STATUS(mast_create_from_json(text, &sim, err, sizeof err), MAST_INVALID_SCENARIO);
  CHECK(sim == NULL);
  CHECK(strstr(err, "/simulation/t_end_s: must be >= 1e-06 s (got 1e-200)") != NULL);
  free(text);
  /* 1e-6 s itself passes that rule (the payloads' separations at 10 and 20 s then do not) */
  text = replaced(base, "\"t_end_s\": 60", "\"t_end_s\": 1e-6");
  CHECK_STATUS(mast_create_from_json(text, &sim, err, sizeof err), MAST_INVALID_SCENARIO);
  CHECK(strstr(err, "/simulation/t_end_s: must be") == NULL);
  CHECK(strstr(err, "must be before the end time /simulation/t_end_s = 1e-06 s") != NULL);
  free(text);

  /* drag of cd 1e300 on 1e300 m^2 (a force of 1e600 N): refused at load */
  text = replaced(base, "\"environment\": {", "\"environment\": {\"drag\": true, ");
  text2 = replaced(text, "\"name\": \"upper_stage\",",
                   "\"name\": \"upper_stage\", \"cd\": 1e300, \"drag_area_m2\": 1e300,");
  CHECK_STATUS(mast_create_from_json(text2, &sim, err, sizeof err), MAST_INVALID_SCENARIO);
  CHECK(strstr(err, "/upper_stage/cd: must be in [0, 100] (got 1e+300)") != NULL);
  CHECK(strstr(err, "/upper_stage/drag_area_m2: must be in [0, 1000000] (got 1e+300)") != NULL);
  free(text);
  free(text2);

  /* a finite but absurd host force on the upper stage while it is hosted in ODE (sat_a's
   * window on ODE's fixed joint opens at 9.8 s): a numerical failure naming the body and the
   * quantity, before ODE */
  text = replaced(base, "\"step\": {", "\"step\": {\"window_joint\": \"ode\", ");
  CHECK_STATUS(mast_create_from_json(text, &sim, err, sizeof err), MAST_OK);
  free(text);
  REQUIRE(sim != NULL);
  CHECK_STATUS(mast_advance_to(sim, 9.9), MAST_OK);
  {
    const double huge[3] = {1e300, 0.0, 0.0};
    CHECK_STATUS(mast_apply_host_force(sim, 0, huge, NULL), MAST_OK);
  }
  CHECK_STATUS(mast_step(sim, 1), MAST_NUMERICAL_FAILURE);
  printf("huge force in ODE: %s\n", mast_errmsg(sim));
  CHECK(strstr(mast_errmsg(sim), "force 1e+300 N of upper_stage cannot enter ODE at t = 9.9 s") !=
        NULL);
  /* the sim is failed until reset, and then runs to its end */
  CHECK_STATUS(mast_step(sim, 1), MAST_FAILED_STATE);
  CHECK_STATUS(mast_reset(sim), MAST_OK);
  CHECK_STATUS(mast_advance_to(sim, 60.0), MAST_OK);
  mast_destroy(sim);
  sim = NULL;

  /* a host that advances by 1e-200 s while a payload is on its joint (single_separation's
   * window opens at t = 0): ODE failed inside dWorldStep and the process aborted; now a
   * numerical failure with the step; a step of 1e-15 s is taken */
  CHECK_STATUS(mast_create_from_file(MAST_SOURCE_DIR "/scenarios/single_separation.json", &sim, err,
                                     sizeof err),
               MAST_OK);
  REQUIRE(sim != NULL);
  CHECK_STATUS(mast_advance_to(sim, 1e-15), MAST_OK);
  CHECK_STATUS(mast_reset(sim), MAST_OK);
  /* since 0.3.0 a time inside the run's own ODE step is interpolated within that step (no ODE
   * step of 1e-200 s is taken): the state there, and the run goes on as it would */
  CHECK_STATUS(mast_advance_to(sim, 1e-200), MAST_OK);
  {
    double t = 0.0;
    CHECK_STATUS(mast_time(sim, &t), MAST_OK);
    CHECK(t == 1e-200);
  }
  CHECK_STATUS(mast_reset(sim), MAST_OK);
  CHECK_STATUS(mast_advance_to(sim, 61.0), MAST_OK);
  mast_destroy(sim);
  sim = NULL;
  /* a host-driven host that prescribes the stage 1e-200 s ahead does make ODE step that far:
   * a numerical failure naming the step, not an abort inside dWorldStep */
  {
    struct mast_create_options co;
    struct mast_body_state us;
    memset(&co, 0, sizeof co);
    co.struct_size = (uint32_t)sizeof co;
    co.flags = MAST_CREATE_HOST_DRIVEN;
    CHECK_STATUS(mast_create_from_file_ex(MAST_SOURCE_DIR "/scenarios/single_separation.json", &co,
                                          &sim, err, sizeof err),
                 MAST_OK);
    REQUIRE(sim != NULL);
    CHECK_STATUS(mast_body_state(sim, 0, &us), MAST_OK);
    CHECK_STATUS(mast_set_upper_stage_state(sim, 1e-200, &us), MAST_OK);
    CHECK_STATUS(mast_advance_to(sim, 1e-200), MAST_NUMERICAL_FAILURE);
    printf("tiny step: %s\n", mast_errmsg(sim));
    CHECK(strstr(mast_errmsg(sim), "an ODE step of 1e-200 s, shorter than 1e-100 s") != NULL);
    mast_destroy(sim);
    sim = NULL;
  }

  /* a campaign on worker threads whose mass sigma is 1e300: the draws (~4e299 kg) bypassed
   * the loader's 1e9 kg and killed a worker; now failed runs, and the campaign goes on */
  {
    struct mast_mc_options o;
    struct mast_mc_result res;
    text = replaced(base, "\"dispersions\": [",
                    "\"dispersions\": [{\"target\": \"sat_a\", \"parameter\": \"mass_kg\", "
                    "\"sigma\": 1e300},");
    CHECK(system("rm -rf c_api_numerics_mc") == 0);
    memset(&o, 0, sizeof o);
    memset(&res, 0, sizeof res);
    o.struct_size = sizeof o;
    o.workers = 2;
    o.runs = 3;
    o.seed = 5;
    o.out_dir = "c_api_numerics_mc";
    o.flags = MAST_MC_THREADS;
    CHECK_STATUS(mast_mc_run_json(text, &o, &res, err, sizeof err), MAST_OK);
    CHECK(res.runs_done == 3);
    CHECK(res.failures == 3);
    free(text);
  }

  /* 50 km up with drag on 10 m^2: the bodies fall through the atmosphere within the minute;
   * they flew on through the Earth and the run said completed */
  text = replaced(base, "\"environment\": {", "\"environment\": {\"drag\": true, ");
  text2 = replaced(text, "\"altitude_m\": 600000", "\"altitude_m\": 50000");
  free(text);
  text = replaced(text2, "\"name\": \"upper_stage\",",
                  "\"name\": \"upper_stage\", \"drag_area_m2\": 10,");
  free(text2);
  text2 = replaced(text, "\"t_end_s\": 60", "\"t_end_s\": 3000");
  free(text);
  /* the payloads with the stage's ballistic coefficient (else the stage brakes into them); the
   * run goes on past a contact (a payload's springs at 50 km up are no match for the drag) */
  text = replaced(text2, "\"upper_stage\": {",
                  "\"collision\": {\"continue_after_collision\": true}, \"upper_stage\": {");
  free(text2);
  text2 = text;
  text = replaced(text2, "\"name\": \"sat_a\",", "\"name\": \"sat_a\", \"drag_area_m2\": 1.5,");
  free(text2);
  text2 = replaced(text, "\"name\": \"nano_b\",", "\"name\": \"nano_b\", \"drag_area_m2\": 0.25,");
  free(text);
  CHECK_STATUS(mast_create_from_json(text2, &sim, err, sizeof err), MAST_OK);
  REQUIRE(sim != NULL);
  CHECK_STATUS(mast_advance_to(sim, 3000.0), MAST_NUMERICAL_FAILURE);
  printf("below ground: %s\n", mast_errmsg(sim));
  CHECK(strstr(mast_errmsg(sim), " is below the Earth's surface at t = ") != NULL);
  CHECK(strstr(mast_errmsg(sim), "m below the WGS-84 ellipsoid") != NULL);
  {
    /* it stops at the first step that ends below: less than one 1 s coast step deep */
    const char* at = strstr(mast_errmsg(sim), " s: ");
    double depth_m = -1.0;
    CHECK(at != NULL && sscanf(at + 4, "%lf", &depth_m) == 1);
    CHECK(depth_m > 0.0 && depth_m < 1000.0);
  }
  CHECK_STATUS(mast_time(sim, &t), MAST_OK);
  CHECK(t > 0.0 && t < 3000.0);
  mast_destroy(sim);
  free(text2);
  free(base);
  return c_test_done("numerics");
}
