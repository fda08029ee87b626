/* Batch Monte Carlo on worker threads (MAST_MC_THREADS, 0.3.0): runs.csv byte-identical to
 * `mast mc` (worker processes) for the same seed, also with two host threads running a
 * campaign each at once; a cancel keeps the rows before it; the 0.2.0 struct size still works;
 * unknown flags are refused; a directory in use (locked by this very call) is refused naming
 * the PID. Run under ThreadSanitizer by make test-tsan. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdint.h>
#include <unistd.h>

#include "c_test.h"

#define MC_SCENARIO MAST_SOURCE_DIR "/test/c_api/mc_small.json"
#define RUNS 8
#define SEED 77u

static struct mast_mc_options options(const char* out_dir, int32_t workers) {
  struct mast_mc_options o;
  memset(&o, 0, sizeof o);
  o.struct_size = (uint32_t)sizeof o;
  o.workers = workers;
  o.runs = RUNS;
  o.seed = SEED;
  o.out_dir = out_dir;
  o.flags = MAST_MC_THREADS;
  return o;
}

typedef struct host_thread {
  const char* out_dir;
  mast_status status;
  char err[1024];
} host_thread;

static void* run_batch(void* arg) {
  host_thread* h = (host_thread*)arg;
  struct mast_mc_options o = options(h->out_dir, 2);
  h->status = mast_mc_run_file(MC_SCENARIO, &o, NULL, h->err, sizeof h->err);
  return NULL;
}

static int32_t cancel_after_3(void* user, int64_t done, int64_t total, int64_t collisions) {
  (void)user;
  (void)total;
  (void)collisions;
  return done >= 3 ? 1 : 0;
}

/* tries a second campaign into the directory the running one holds */
static int32_t try_same_dir(void* user, int64_t done, int64_t total, int64_t collisions) {
  char* err = (char*)user;
  (void)total;
  (void)collisions;
  if (done == 1) {
    struct mast_mc_options o = options("mc_threads_out_busy", 1);
    mast_status st = mast_mc_run_file(MC_SCENARIO, &o, NULL, err, 1024);
    if (st != MAST_IO_ERROR) strcpy(err, "not refused");
  }
  return 0;
}

int main(void) {
  char err[1024], busy_err[1024], cmd[4096], pid_text[64];
  struct mast_mc_options o;
  struct mast_mc_result res;
  host_thread h[2];
  pthread_t t[2];
  char *ref, *csv;
  int i, rc;

  rc = system("rm -rf mc_threads_out_cli mc_threads_out_t3 mc_threads_out_h0 mc_threads_out_h1 "
              "mc_threads_out_cancel mc_threads_out_old mc_threads_out_busy mc_threads_out_err");
  CHECK(rc == 0);
  snprintf(cmd, sizeof cmd,
           "\"%s\" mc \"%s\" --runs %d --seed %u --threads 2 --out mc_threads_out_cli --quiet",
           MAST_CLI, MC_SCENARIO, RUNS, SEED);
  CHECK(system(cmd) == 0);
  ref = c_test_read_file("mc_threads_out_cli/runs.csv");
  REQUIRE(ref != NULL);

  /* three worker threads */
  o = options("mc_threads_out_t3", 3);
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, &res, err, sizeof err), MAST_OK);
  CHECK(res.runs_done == RUNS);
  csv = c_test_read_file("mc_threads_out_t3/runs.csv");
  REQUIRE(csv != NULL);
  CHECK(strcmp(csv, ref) == 0);
  free(csv);

  /* a multi-threaded host: two campaigns at once, each on two worker threads */
  h[0].out_dir = "mc_threads_out_h0";
  h[1].out_dir = "mc_threads_out_h1";
  for (i = 0; i < 2; ++i) REQUIRE(pthread_create(&t[i], NULL, run_batch, &h[i]) == 0);
  for (i = 0; i < 2; ++i) pthread_join(t[i], NULL);
  for (i = 0; i < 2; ++i) {
    char path[256];
    CHECK_STATUS(h[i].status, MAST_OK);
    snprintf(path, sizeof path, "%s/runs.csv", h[i].out_dir);
    csv = c_test_read_file(path);
    REQUIRE(csv != NULL);
    CHECK(strcmp(csv, ref) == 0);
    free(csv);
  }

  /* cancelled after 3 rows: the header and rows 0..2 exactly */
  o = options("mc_threads_out_cancel", 2);
  o.progress = cancel_after_3;
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, &res, err, sizeof err), MAST_CANCELLED);
  CHECK(res.runs_done == 3);
  csv = c_test_read_file("mc_threads_out_cancel/runs.csv");
  REQUIRE(csv != NULL);
  {
    const char* p = ref;
    int k;
    for (k = 0; k < 4; ++k) p = strchr(p, '\n') + 1;
    CHECK(strlen(csv) == (size_t)(p - ref));
    CHECK(strncmp(csv, ref, (size_t)(p - ref)) == 0);
  }
  free(csv);
  o = options("mc_threads_out_cancel", 2);
  o.resume = 1;
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, &res, err, sizeof err), MAST_OK);
  csv = c_test_read_file("mc_threads_out_cancel/runs.csv");
  REQUIRE(csv != NULL);
  CHECK(strcmp(csv, ref) == 0);
  free(csv);

  /* a 0.2.0 caller (struct_size 56, no flags): worker processes, the same rows */
  o = options("mc_threads_out_old", 2);
  o.struct_size = 56;
  o.flags = 0;
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, &res, err, sizeof err), MAST_OK);
  csv = c_test_read_file("mc_threads_out_old/runs.csv");
  REQUIRE(csv != NULL);
  CHECK(strcmp(csv, ref) == 0);
  free(csv);

  /* an unknown flag, and a struct smaller than 0.2.0's */
  o = options("mc_threads_out_err", 2);
  o.flags = 2u;
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, NULL, err, sizeof err), MAST_INVALID_ARGUMENT);
  CHECK(strstr(err, "flags") != NULL);
  o = options("mc_threads_out_err", 2);
  o.struct_size = 48;
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, NULL, err, sizeof err), MAST_INVALID_ARGUMENT);

  /* the directory is locked while its campaign runs: a second call into it is refused */
  busy_err[0] = '\0';
  o = options("mc_threads_out_busy", 1);
  o.progress = try_same_dir;
  o.user = busy_err;
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, NULL, err, sizeof err), MAST_OK);
  snprintf(pid_text, sizeof pid_text, "PID %ld", (long)getpid());
  CHECK(strstr(busy_err, pid_text) != NULL);
  if (strstr(busy_err, pid_text) == NULL) fprintf(stderr, "refusal: %s\n", busy_err);

  free(ref);
  return c_test_done("mc_threads_test");
}
