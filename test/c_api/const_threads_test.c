/* Two threads reading one handle at once with queries (functions taking const mast_sim*): they
 * get what one thread alone gets, and each thread sees its own error messages (mast.h: messages
 * per handle and per thread; a query never writes the handle). make test-tsan runs it under
 * ThreadSanitizer. */
#include <pthread.h>

#include "c_test.h"

#define ROUNDS 300
#define MAX_BODIES 16
#define MAX_EVENTS 64

typedef struct snapshot {
  double t_s;
  int32_t bodies, events, pairs, finished, failed;
  double states[MAX_BODIES * MAST_STATE_COLUMNS];
  struct mast_body_state one[MAX_BODIES];
  struct mast_body_state_lvlh lvlh[MAX_BODIES];
  char event_text[MAX_EVENTS][160];
  double event_t[MAX_EVENTS];
  double min_surface[MAX_BODIES * MAX_BODIES];
} snapshot;

typedef struct reader {
  const mast_sim* sim;
  int id; /* 0 or 1: each asks for a different bad thing */
  int mismatches;
  int message_errors;
  const snapshot* expected;
} reader;

static void take(const mast_sim* sim, snapshot* s) {
  int32_t i;
  memset(s, 0, sizeof *s);
  mast_time(sim, &s->t_s);
  mast_body_count(sim, &s->bodies);
  mast_event_count(sim, &s->events);
  mast_pair_count(sim, &s->pairs);
  mast_finished(sim, &s->finished);
  mast_failed(sim, &s->failed);
  mast_body_states(sim, s->bodies, s->states);
  for (i = 0; i < s->bodies && i < MAX_BODIES; ++i) {
    mast_body_state(sim, i, &s->one[i]);
    mast_body_state_lvlh(sim, i, &s->lvlh[i]);
  }
  for (i = 0; i < s->events && i < MAX_EVENTS; ++i) {
    struct mast_event e;
    mast_event(sim, i, &e);
    s->event_t[i] = e.t_s;
    snprintf(s->event_text[i], sizeof s->event_text[i], "%s %s", e.kind_name, e.detail);
  }
  for (i = 0; i < s->pairs && i < MAX_BODIES * MAX_BODIES; ++i) {
    struct mast_pair p;
    mast_pair(sim, i, &p);
    s->min_surface[i] = p.min_surface_m;
  }
}

static void* read_loop(void* arg) {
  reader* r = (reader*)arg;
  static snapshot mine[2];
  snapshot* s = &mine[r->id];
  int k;
  for (k = 0; k < ROUNDS; ++k) {
    const char* msg;
    const char* name = NULL;
    int32_t index = 0;
    take(r->sim, s);
    if (memcmp(s, r->expected, sizeof *s) != 0) ++r->mismatches;
    /* a failing query: this thread's message, whatever the other thread does */
    if (r->id == 0) {
      if (mast_body_name(r->sim, 1000 + k, &name) != MAST_OUT_OF_RANGE) ++r->message_errors;
      msg = mast_errmsg(r->sim);
      {
        char want[32];
        snprintf(want, sizeof want, "body %d ", 1000 + k);
        if (strstr(msg, want) == NULL) ++r->message_errors;
      }
    } else {
      if (mast_body_index(r->sim, "no_such_body_here", &index) != MAST_NOT_FOUND)
        ++r->message_errors;
      msg = mast_errmsg(r->sim);
      if (strstr(msg, "no_such_body_here") == NULL) ++r->message_errors;
    }
    /* the message stays put until this thread's next call on the handle */
    if (strlen(msg) == 0) ++r->message_errors;
    /* a successful query: "" for this thread */
    if (mast_time(r->sim, &s->t_s) != MAST_OK || mast_errmsg(r->sim)[0] != '\0')
      ++r->message_errors;
  }
  return NULL;
}

int main(void) {
  char err[512];
  mast_sim* sim = NULL;
  static snapshot expected;
  reader readers[2];
  pthread_t th[2];
  int i;
  const char* before;
  CHECK_STATUS(mast_create_from_file(DEMO_SCENARIO, &sim, err, sizeof err), MAST_OK);
  REQUIRE(sim != NULL);
  /* in the mini-satellite's separation (events with details, bodies in ODE) */
  CHECK_STATUS(mast_advance_to(sim, 1300.5), MAST_OK);
  take(sim, &expected);
  REQUIRE(expected.events > 0 && expected.events <= MAX_EVENTS);
  REQUIRE(expected.bodies <= MAX_BODIES);
  /* this (main) thread's message is its own: the readers' failures do not reach it */
  CHECK_STATUS(mast_body_index(sim, "main_thread_typo", NULL), MAST_INVALID_ARGUMENT);
  before = mast_errmsg(sim);
  CHECK(strstr(before, "mast_body_index") != NULL);
  for (i = 0; i < 2; ++i) {
    memset(&readers[i], 0, sizeof readers[i]);
    readers[i].sim = sim;
    readers[i].id = i;
    readers[i].expected = &expected;
    REQUIRE(pthread_create(&th[i], NULL, read_loop, &readers[i]) == 0);
  }
  for (i = 0; i < 2; ++i) REQUIRE(pthread_join(th[i], NULL) == 0);
  for (i = 0; i < 2; ++i) {
    CHECK(readers[i].mismatches == 0);
    CHECK(readers[i].message_errors == 0);
  }
  /* the same pointer, the same text */
  CHECK(mast_errmsg(sim) == before);
  CHECK(strstr(before, "mast_body_index") != NULL);
  /* the handle then steps on as usual */
  CHECK_STATUS(mast_advance_to(sim, 1400.0), MAST_OK);
  CHECK(mast_errmsg(sim)[0] == '\0');
  mast_destroy(sim);
  return c_test_done("const_threads_test");
}
