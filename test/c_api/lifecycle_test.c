/* Lifecycle: version, create from text and from file, destroy(NULL), bodies, stepping to the
 * end, reset reproduces the run, events (by index and by cursor), pairs, joint loads. */
#include <math.h>

#include "c_test.h"

#define MAX_BODIES 16

static void final_states(mast_sim* sim, struct mast_body_state* out, int32_t* count) {
  int32_t i, finished = 0;
  CHECK_STATUS(mast_advance_to(sim, 1e9), MAST_OK);
  CHECK_STATUS(mast_finished(sim, &finished), MAST_OK);
  CHECK(finished == 1);
  CHECK_STATUS(mast_body_count(sim, count), MAST_OK);
  REQUIRE(*count > 0 && *count <= MAX_BODIES);
  for (i = 0; i < *count; ++i) CHECK_STATUS(mast_body_state(sim, i, &out[i]), MAST_OK);
}

int main(void) {
  char err[1024];
  mast_sim *a = NULL, *b = NULL;
  struct mast_body_state sa[MAX_BODIES], sb[MAX_BODIES];
  int32_t na = 0, nb = 0, i, k, n, idx = -1, got = 0, seps = 0, frees = 0;
  double t = -1.0, t_end = 0.0;
  const char* name = NULL;
  char* text;
  struct mast_event ev;

  /* version: the header and the library agree */
  CHECK(mast_version_number() == MAST_VERSION_NUMBER);
  CHECK(strcmp(mast_version_string(), MAST_VERSION_TEXT) == 0);
  mast_destroy(NULL);

  /* from a file and from the same text */
  CHECK_STATUS(mast_create_from_file(DEMO_SCENARIO, &a, err, sizeof err), MAST_OK);
  REQUIRE(a != NULL);
  CHECK(err[0] == '\0');
  CHECK(mast_errmsg(a)[0] == '\0');
  text = c_test_read_file(DEMO_SCENARIO);
  REQUIRE(text != NULL);
  CHECK_STATUS(mast_create_from_json(text, &b, err, sizeof err), MAST_OK);
  REQUIRE(b != NULL);
  free(text);

  CHECK_STATUS(mast_time(a, &t), MAST_OK);
  CHECK(t == 0.0);
  CHECK_STATUS(mast_end_time(a, &t_end), MAST_OK);
  CHECK(t_end == 6000.0);
  CHECK_STATUS(mast_body_count(a, &n), MAST_OK);
  CHECK(n == 7);
  CHECK_STATUS(mast_body_name(a, 0, &name), MAST_OK);
  CHECK(strcmp(name, "upper_stage") == 0);
  for (i = 0; i < n; ++i) {
    CHECK_STATUS(mast_body_name(a, i, &name), MAST_OK);
    CHECK_STATUS(mast_body_index(a, name, &idx), MAST_OK);
    CHECK(idx == i);
  }

  /* a few single steps, then exactly onto a time */
  CHECK_STATUS(mast_step(a, 3), MAST_OK);
  CHECK_STATUS(mast_time(a, &t), MAST_OK);
  CHECK(t > 0.0);
  CHECK_STATUS(mast_step(a, 0), MAST_OK);
  CHECK_STATUS(mast_advance_to(a, 1234.5678), MAST_OK);
  CHECK_STATUS(mast_time(a, &t), MAST_OK);
  CHECK(t == 1234.5678);
  {
    struct mast_body_state s;
    struct mast_body_state_lvlh l;
    double qn;
    CHECK_STATUS(mast_body_state(a, 0, &s), MAST_OK);
    qn = s.quat_body_to_eci_wxyz[0] * s.quat_body_to_eci_wxyz[0] +
         s.quat_body_to_eci_wxyz[1] * s.quat_body_to_eci_wxyz[1] +
         s.quat_body_to_eci_wxyz[2] * s.quat_body_to_eci_wxyz[2] +
         s.quat_body_to_eci_wxyz[3] * s.quat_body_to_eci_wxyz[3];
    CHECK(fabs(qn - 1.0) < 1e-12);
    CHECK(fabs(sqrt(s.pos_eci_m[0] * s.pos_eci_m[0] + s.pos_eci_m[1] * s.pos_eci_m[1] +
                    s.pos_eci_m[2] * s.pos_eci_m[2]) - 7178137.0) < 50e3);
    CHECK_STATUS(mast_body_state_lvlh(a, 0, &l), MAST_OK);
    CHECK(l.pos_lvlh_m[0] == 0.0 && l.vel_lvlh_mps[2] == 0.0);
    /* the mini-satellite left at 1300 s: it is near the upper stage, moving away slowly */
    CHECK_STATUS(mast_body_state_lvlh(a, 1, &l), MAST_OK);
    CHECK(fabs(l.pos_lvlh_m[0]) + fabs(l.pos_lvlh_m[1]) + fabs(l.pos_lvlh_m[2]) < 100.0);
  }

  /* to the end: text and file give the same states, bit for bit (a stopped on the way at
   * 1234.5678 s, which changes its steps: it is not compared) */
  final_states(b, sa, &na);
  {
    mast_sim* c = NULL;
    CHECK_STATUS(mast_create_from_file(DEMO_SCENARIO, &c, err, sizeof err), MAST_OK);
    REQUIRE(c != NULL);
    final_states(c, sb, &nb);
    CHECK(na == nb);
    CHECK(memcmp(sa, sb, sizeof(struct mast_body_state) * (size_t)na) == 0);
    /* reset: back to t = 0, and the same run again */
    CHECK_STATUS(mast_reset(c), MAST_OK);
    CHECK_STATUS(mast_time(c, &t), MAST_OK);
    CHECK(t == 0.0);
    CHECK_STATUS(mast_event_count(c, &n), MAST_OK);
    CHECK(n == 0);
    final_states(c, sb, &nb);
    CHECK(memcmp(sa, sb, sizeof(struct mast_body_state) * (size_t)na) == 0);
    mast_destroy(c);
  }
  final_states(a, sb, &nb);
  CHECK_STATUS(mast_time(a, &t), MAST_OK);
  CHECK(t == 6000.0);
  /* stepping a finished sim does nothing */
  CHECK_STATUS(mast_step(a, 10), MAST_OK);
  CHECK_STATUS(mast_time(a, &t), MAST_OK);
  CHECK(t == 6000.0);

  /* events: by index and by the cursor, the same list */
  CHECK_STATUS(mast_event_count(a, &n), MAST_OK);
  CHECK(n > 10);
  for (k = 0; k < n; ++k) {
    struct mast_event e2;
    CHECK_STATUS(mast_event(a, k, &ev), MAST_OK);
    CHECK_STATUS(mast_next_event(a, &e2, &got), MAST_OK);
    CHECK(got == 1);
    CHECK(e2.t_s == ev.t_s && e2.kind == ev.kind && e2.body == ev.body);
    CHECK(ev.kind_name != NULL && ev.detail != NULL);
    CHECK(ev.body >= 0 && ev.body < na);
    if (ev.kind == MAST_EVENT_FREE_FLIGHT) ++frees;
  }
  CHECK_STATUS(mast_next_event(a, &ev, &got), MAST_OK);
  CHECK(got == 0);
  CHECK_STATUS(mast_separation_count(a, &seps), MAST_OK);
  CHECK(seps == 4);
  CHECK(frees == seps);
  for (k = 0; k < seps; ++k) {
    struct mast_separation s;
    CHECK_STATUS(mast_separation(a, k, &s), MAST_OK);
    CHECK(s.body > 0 && s.t_free_s >= s.t_release_s);
    CHECK(s.rel_vel_attachment_mps[2] > 0.0);
  }

  /* pairs: every pair of bodies, minimum clearance positive and finite for active ones */
  CHECK_STATUS(mast_pair_count(a, &n), MAST_OK);
  CHECK(n == na * (na - 1) / 2);
  for (k = 0; k < n; ++k) {
    struct mast_pair p;
    CHECK_STATUS(mast_pair(a, k, &p), MAST_OK);
    CHECK(p.body_a < p.body_b);
    if (p.active) CHECK(p.min_surface_m > 0.0 && isfinite(p.min_surface_m));
    CHECK((p.flags & (MAST_FLAG_GEOMETRY | MAST_FLAG_CONSTANT_SPHERES)) == 0);
  }
  /* joint loads are sampled while payloads sit on their joints */
  CHECK_STATUS(mast_joint_load_count(a, &n), MAST_OK);
  CHECK(n > 0);
  {
    struct mast_joint_load j;
    CHECK_STATUS(mast_joint_load(a, 0, &j), MAST_OK);
    CHECK(j.body > 0 && j.joint_active == 1);
  }

  /* a host-commanded separation: the micro-satellite goes at 100 s instead of 3500 s */
  CHECK_STATUS(mast_reset(a), MAST_OK);
  CHECK_STATUS(mast_body_index(a, "micro_sat_1", &idx), MAST_OK);
  CHECK_STATUS(mast_advance_to(a, 100.0), MAST_OK);
  CHECK_STATUS(mast_separate_now(a, idx), MAST_OK);
  CHECK_STATUS(mast_separate_now(a, idx), MAST_NOT_ATTACHED);
  CHECK_STATUS(mast_advance_to(a, 110.0), MAST_OK);
  CHECK_STATUS(mast_separation_count(a, &seps), MAST_OK);
  CHECK(seps == 1);
  {
    struct mast_separation s;
    CHECK_STATUS(mast_separation(a, 0, &s), MAST_OK);
    CHECK(s.body == idx && s.t_command_s == 100.0);
  }

  /* a host force on a free flier over one step changes its velocity by F dt / m */
  {
    struct mast_body_state s0, s1, r0, r1;
    double f[3] = {0.0, 0.0, 0.0}, t0 = 0.0, t1 = 0.0;
    int32_t ff = -1;
    mast_sim* ref = NULL;
    CHECK_STATUS(mast_create_from_file(DEMO_SCENARIO, &ref, err, sizeof err), MAST_OK);
    REQUIRE(ref != NULL);
    CHECK_STATUS(mast_reset(a), MAST_OK);
    CHECK_STATUS(mast_body_index(a, "free_flier_along_track", &ff), MAST_OK);
    CHECK_STATUS(mast_advance_to(a, 10.0), MAST_OK);
    CHECK_STATUS(mast_advance_to(ref, 10.0), MAST_OK);
    CHECK_STATUS(mast_body_state(a, ff, &s0), MAST_OK);
    CHECK_STATUS(mast_body_state(ref, ff, &r0), MAST_OK);
    CHECK(memcmp(&s0, &r0, sizeof s0) == 0);
    f[0] = 10.0;
    CHECK_STATUS(mast_apply_host_force(a, ff, f, NULL), MAST_OK);
    CHECK_STATUS(mast_time(a, &t0), MAST_OK);
    CHECK_STATUS(mast_step(a, 1), MAST_OK);
    CHECK_STATUS(mast_step(ref, 1), MAST_OK);
    CHECK_STATUS(mast_time(a, &t1), MAST_OK);
    CHECK_STATUS(mast_body_state(a, ff, &s1), MAST_OK);
    CHECK_STATUS(mast_body_state(ref, ff, &r1), MAST_OK);
    /* the free flier has 5 kg: dv = 10 N * dt / 5 kg along ECI x (to the gravity gradient over
     * the ~1 m it moved apart in the step, ~1e-6 m/s) */
    CHECK(fabs((s1.vel_eci_mps[0] - r1.vel_eci_mps[0]) - 10.0 * (t1 - t0) / 5.0) < 1e-5);
    CHECK(fabs(s1.vel_eci_mps[1] - r1.vel_eci_mps[1]) < 1e-5);
    /* the next step has no host load: the velocity difference stays (drifts only with gravity) */
    CHECK_STATUS(mast_step(a, 1), MAST_OK);
    CHECK_STATUS(mast_step(ref, 1), MAST_OK);
    CHECK_STATUS(mast_body_state(a, ff, &s0), MAST_OK);
    CHECK_STATUS(mast_body_state(ref, ff, &r0), MAST_OK);
    CHECK(fabs((s0.vel_eci_mps[0] - r0.vel_eci_mps[0]) - 10.0 * (t1 - t0) / 5.0) < 1e-4);
    /* the upper stage is not touched */
    CHECK_STATUS(mast_body_state(a, 0, &s0), MAST_OK);
    CHECK_STATUS(mast_body_state(ref, 0, &r0), MAST_OK);
    CHECK(memcmp(&s0, &r0, sizeof s0) == 0);
    mast_destroy(ref);
  }

  mast_destroy(a);
  mast_destroy(b);
  return c_test_done("lifecycle_test");
}
