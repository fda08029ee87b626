/* Every error path: bad JSON and invalid scenarios with the message in errbuf (truncated
 * safely), NULL pointers, bad indices, names not found, non-finite inputs, going back in time,
 * a numerical failure that leaves the sim failed until mast_reset. Never a crash. */
#include <math.h>

#include "c_test.h"

int main(void) {
  char err[512];
  char tiny[8];
  mast_sim* sim = (mast_sim*)&err; /* must be overwritten with NULL on failure */
  struct mast_body_state s;
  struct mast_body_state_lvlh l;
  struct mast_event ev;
  struct mast_pair p;
  struct mast_joint_load j;
  struct mast_separation sep;
  int32_t i32 = 0, n = 0;
  double d = 0.0;
  const char* name = NULL;
  const double nan3[3] = {NAN, 0.0, 0.0};
  const double inf3[3] = {0.0, 0.0, INFINITY};
  const double big[3] = {1e15, 0.0, 0.0};

  /* bad JSON: a status, the parser's message in errbuf, no handle */
  CHECK_STATUS(mast_create_from_json("{ \"schema_version\": 1, ", &sim, err, sizeof err),
               MAST_INVALID_SCENARIO);
  CHECK(sim == NULL);
  CHECK(strlen(err) > 0);
  printf("bad JSON: %s", err);
  /* a valid JSON that breaks the rules: each diagnostic "path: message" on its own line */
  sim = (mast_sim*)&err;
  CHECK_STATUS(mast_create_from_json("{\"schema_version\": 1, \"upper_stage\": {\"mass_kg\": -1}}",
                                     &sim, err, sizeof err),
               MAST_INVALID_SCENARIO);
  CHECK(sim == NULL);
  CHECK(strchr(err, '\n') != NULL);
  CHECK(strstr(err, "/upper_stage/mass_kg") != NULL);
  printf("invalid scenario:\n%s", err);
  /* truncated into a tiny buffer, still NUL-terminated */
  memset(tiny, 'x', sizeof tiny);
  CHECK_STATUS(mast_create_from_json("not json", &sim, tiny, sizeof tiny), MAST_INVALID_SCENARIO);
  CHECK(tiny[sizeof tiny - 1] == '\0' && strlen(tiny) == sizeof tiny - 1);
  /* the size the whole message needed: more than the tiny buffer held */
  CHECK(mast_errbuf_needed() > sizeof tiny);
  CHECK_STATUS(mast_create_from_json("not json", &sim, err, sizeof err), MAST_INVALID_SCENARIO);
  CHECK(mast_errbuf_needed() == strlen(err) + 1);
  /* errbuf NULL is fine (the size is still known); a non-NULL errbuf of size 0 is refused
   * before anything is done (the header's rule), and the handle is not touched */
  CHECK_STATUS(mast_create_from_json("not json", &sim, NULL, 0), MAST_INVALID_SCENARIO);
  CHECK(mast_errbuf_needed() == strlen(err) + 1);
  sim = (mast_sim*)&err;
  CHECK_STATUS(mast_create_from_json("not json", &sim, tiny, 0), MAST_INVALID_ARGUMENT);
  CHECK(sim == (mast_sim*)&err);
  CHECK_STATUS(mast_create_from_file(DEMO_SCENARIO, &sim, tiny, 0), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_mc_run_file(DEMO_SCENARIO, NULL, NULL, tiny, 0), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_create_from_json("{}", &sim, err, sizeof err), MAST_INVALID_SCENARIO);
  CHECK(sim == NULL);
  /* success: "" in errbuf, and the size 1 */
  CHECK_STATUS(mast_create_from_file(DEMO_SCENARIO, &sim, err, sizeof err), MAST_OK);
  CHECK(err[0] == '\0' && mast_errbuf_needed() == 1);
  mast_destroy(sim);
  sim = NULL;
  /* a missing file */
  CHECK_STATUS(mast_create_from_file(MAST_SOURCE_DIR "/no/such/file.json", &sim, err, sizeof err),
               MAST_INVALID_SCENARIO);
  CHECK(sim == NULL && strlen(err) > 0);
  printf("missing file: %s", err);
  /* NULL arguments to create */
  CHECK_STATUS(mast_create_from_json(NULL, &sim, err, sizeof err), MAST_INVALID_ARGUMENT);
  CHECK(strstr(err, "json_text") != NULL);
  CHECK_STATUS(mast_create_from_json("{}", NULL, err, sizeof err), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_create_from_file(NULL, &sim, err, sizeof err), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_create_from_file(DEMO_SCENARIO, NULL, err, sizeof err), MAST_INVALID_ARGUMENT);

  /* a NULL handle everywhere */
  mast_destroy(NULL);
  CHECK(strlen(mast_errmsg(NULL)) > 0);
  CHECK_STATUS(mast_reset(NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_step(NULL, 1), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_advance_to(NULL, 1.0), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_time(NULL, &d), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_end_time(NULL, &d), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_finished(NULL, &i32), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_stopped_by_collision(NULL, &i32), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_body_count(NULL, &i32), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_body_index(NULL, "upper_stage", &i32), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_body_name(NULL, 0, &name), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_body_state(NULL, 0, &s), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_body_state_lvlh(NULL, 0, &l), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_event_count(NULL, &i32), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_event(NULL, 0, &ev), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_next_event(NULL, &ev, &i32), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_separation_count(NULL, &i32), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_separation(NULL, 0, &sep), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_pair_count(NULL, &i32), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_pair(NULL, 0, &p), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_joint_load_count(NULL, &i32), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_joint_load(NULL, 0, &j), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_separate_now(NULL, 1), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_apply_host_force(NULL, 1, big, NULL), MAST_INVALID_ARGUMENT);

  CHECK_STATUS(mast_create_from_file(DEMO_SCENARIO, &sim, err, sizeof err), MAST_OK);
  REQUIRE(sim != NULL);
  CHECK_STATUS(mast_body_count(sim, &n), MAST_OK);

  /* NULL outputs, each with a message naming the argument */
  CHECK_STATUS(mast_time(sim, NULL), MAST_INVALID_ARGUMENT);
  CHECK(strstr(mast_errmsg(sim), "mast_time") != NULL);
  CHECK_STATUS(mast_end_time(sim, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_finished(sim, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_stopped_by_collision(sim, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_body_count(sim, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_body_index(sim, NULL, &i32), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_body_index(sim, "upper_stage", NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_body_name(sim, 0, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_body_state(sim, 0, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_body_state_lvlh(sim, 0, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_event_count(sim, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_event(sim, 0, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_next_event(sim, NULL, &i32), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_next_event(sim, &ev, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_separation_count(sim, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_separation(sim, 0, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_pair_count(sim, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_pair(sim, 0, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_joint_load_count(sim, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_joint_load(sim, 0, NULL), MAST_INVALID_ARGUMENT);
  /* a successful call clears the message */
  CHECK_STATUS(mast_time(sim, &d), MAST_OK);
  CHECK(mast_errmsg(sim)[0] == '\0');

  /* indices out of range */
  CHECK_STATUS(mast_body_name(sim, -1, &name), MAST_OUT_OF_RANGE);
  CHECK_STATUS(mast_body_name(sim, n, &name), MAST_OUT_OF_RANGE);
  CHECK(strstr(mast_errmsg(sim), "outside") != NULL);
  printf("bad index: %s\n", mast_errmsg(sim));
  CHECK_STATUS(mast_body_state(sim, n, &s), MAST_OUT_OF_RANGE);
  CHECK_STATUS(mast_body_state(sim, -5, &s), MAST_OUT_OF_RANGE);
  CHECK_STATUS(mast_body_state_lvlh(sim, n, &l), MAST_OUT_OF_RANGE);
  CHECK_STATUS(mast_event(sim, 0, &ev), MAST_OUT_OF_RANGE); /* no event yet at t = 0 */
  CHECK_STATUS(mast_separation(sim, 0, &sep), MAST_OUT_OF_RANGE);
  CHECK_STATUS(mast_pair_count(sim, &i32), MAST_OK);
  CHECK_STATUS(mast_pair(sim, i32, &p), MAST_OUT_OF_RANGE);
  CHECK_STATUS(mast_pair(sim, -1, &p), MAST_OUT_OF_RANGE);
  CHECK_STATUS(mast_joint_load(sim, 0, &j), MAST_OUT_OF_RANGE);
  CHECK_STATUS(mast_separate_now(sim, n), MAST_OUT_OF_RANGE);
  CHECK_STATUS(mast_apply_host_force(sim, -1, big, NULL), MAST_OUT_OF_RANGE);
  /* names not found */
  CHECK_STATUS(mast_body_index(sim, "no_such_body", &i32), MAST_NOT_FOUND);
  CHECK(i32 == -1);
  CHECK(strstr(mast_errmsg(sim), "no_such_body") != NULL);
  CHECK_STATUS(mast_body_index(sim, "", &i32), MAST_NOT_FOUND);
  /* the upper stage cannot be separated */
  CHECK_STATUS(mast_separate_now(sim, 0), MAST_NOT_ATTACHED);
  /* non-finite and out-of-range inputs */
  CHECK_STATUS(mast_step(sim, -1), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_advance_to(sim, NAN), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_advance_to(sim, INFINITY), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_advance_to(sim, -INFINITY), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_apply_host_force(sim, 1, nan3, NULL), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_apply_host_force(sim, 1, NULL, inf3), MAST_INVALID_ARGUMENT);
  CHECK_STATUS(mast_apply_host_force(sim, 1, NULL, NULL), MAST_OK);
  CHECK_STATUS(mast_advance_to(sim, 50.0), MAST_OK);
  CHECK_STATUS(mast_advance_to(sim, 10.0), MAST_OUT_OF_RANGE);
  CHECK(strstr(mast_errmsg(sim), "before") != NULL);
  CHECK_STATUS(mast_time(sim, &d), MAST_OK);
  CHECK(d == 50.0);

  /* a numerical failure: an absurd host force makes the free flier run away */
  {
    int32_t ff = -1, finished = 0, failed = -1;
    CHECK_STATUS(mast_body_index(sim, "free_flier_along_track", &ff), MAST_OK);
    CHECK_STATUS(mast_failed(sim, &failed), MAST_OK);
    CHECK(failed == 0);
    CHECK_STATUS(mast_failed(sim, NULL), MAST_INVALID_ARGUMENT);
    CHECK_STATUS(mast_failed(NULL, &failed), MAST_INVALID_ARGUMENT);
    CHECK_STATUS(mast_apply_host_force(sim, ff, big, NULL), MAST_OK);
    CHECK_STATUS(mast_step(sim, 1), MAST_NUMERICAL_FAILURE);
    CHECK(strlen(mast_errmsg(sim)) > 0);
    printf("numerical failure: %s\n", mast_errmsg(sim));
    /* the loop's condition can see it: failed, not finished */
    CHECK_STATUS(mast_failed(sim, &failed), MAST_OK);
    CHECK(failed == 1);
    /* failed until reset: advancing and commanding are refused, queries still answer */
    CHECK_STATUS(mast_step(sim, 1), MAST_FAILED_STATE);
    CHECK(strstr(mast_errmsg(sim), "mast_reset") != NULL);
    CHECK_STATUS(mast_advance_to(sim, 100.0), MAST_FAILED_STATE);
    CHECK_STATUS(mast_separate_now(sim, 1), MAST_FAILED_STATE);
    CHECK_STATUS(mast_apply_host_force(sim, 1, NULL, NULL), MAST_FAILED_STATE);
    CHECK_STATUS(mast_time(sim, &d), MAST_OK);
    CHECK_STATUS(mast_finished(sim, &finished), MAST_OK);
    CHECK_STATUS(mast_body_state(sim, ff, &s), MAST_OK);
    CHECK(finished == 0);
    /* the message is that of this thread's last call on the handle: a successful query's "" */
    CHECK_STATUS(mast_failed(sim, &failed), MAST_OK);
    CHECK(failed == 1 && mast_errmsg(sim)[0] == '\0');
    /* reset clears it */
    CHECK_STATUS(mast_reset(sim), MAST_OK);
    CHECK_STATUS(mast_failed(sim, &failed), MAST_OK);
    CHECK(failed == 0);
    CHECK_STATUS(mast_advance_to(sim, 100.0), MAST_OK);
    CHECK_STATUS(mast_time(sim, &d), MAST_OK);
    CHECK(d == 100.0);
  }

  /* a collision stops the run: finished, stopped, a collision event and flags */
  {
    mast_sim* c = NULL;
    int32_t stopped = 0, finished = 0, k, m = 0, flagged = 0, collisions = 0;
    CHECK_STATUS(mast_create_from_file(COLLISION_SCENARIO, &c, err, sizeof err), MAST_OK);
    REQUIRE(c != NULL);
    CHECK_STATUS(mast_advance_to(c, 1e9), MAST_OK);
    CHECK_STATUS(mast_stopped_by_collision(c, &stopped), MAST_OK);
    CHECK_STATUS(mast_finished(c, &finished), MAST_OK);
    CHECK(stopped == 1 && finished == 1);
    CHECK_STATUS(mast_time(c, &d), MAST_OK);
    CHECK(d < 6000.0);
    CHECK_STATUS(mast_advance_to(c, d), MAST_OK);
    CHECK_STATUS(mast_pair_count(c, &m), MAST_OK);
    for (k = 0; k < m; ++k) {
      CHECK_STATUS(mast_pair(c, k, &p), MAST_OK);
      if (p.flags & MAST_FLAG_GEOMETRY) ++flagged;
    }
    CHECK(flagged == 1);
    CHECK_STATUS(mast_event_count(c, &m), MAST_OK);
    for (k = 0; k < m; ++k) {
      CHECK_STATUS(mast_event(c, k, &ev), MAST_OK);
      if (ev.kind == MAST_EVENT_COLLISION) {
        ++collisions;
        CHECK(strcmp(ev.kind_name, "collision") == 0);
        CHECK(ev.other >= 0);
      }
    }
    CHECK(collisions == 1);
    mast_destroy(c);
  }

  /* every status has a name; unknown values too */
  CHECK(strcmp(mast_status_name(MAST_FAILED_STATE), "MAST_FAILED_STATE") == 0);
  CHECK(strcmp(mast_status_name((mast_status)99), "MAST_UNKNOWN") == 0);
  CHECK(strcmp(mast_status_name(MAST_HOST_STATE_NEEDED), "MAST_HOST_STATE_NEEDED") == 0);

  mast_destroy(sim);
  return c_test_done("errors_test");
}
