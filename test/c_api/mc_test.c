/* Monte Carlo through the ABI: a batch run equals `mast mc` byte for byte, a callback cancels
 * it cleanly and a resume completes it, one dispersed draw (mast_create_from_file_ex) equals
 * its campaign row exactly, and the options' errors. */
#include <math.h>
#include <stdint.h>

#include "c_test.h"

#define MC_SCENARIO MAST_SOURCE_DIR "/test/c_api/mc_small.json"
#define RUNS 6
#define SEED 4242u
#define MAX_FIELDS 256
#define MAX_LINE 16384

static int file_exists(const char* path) {
  FILE* f = fopen(path, "rb");
  if (f == NULL) return 0;
  fclose(f);
  return 1;
}

/* line k (0 = header) of a text, copied into out; 1 if there is one */
static int get_line(const char* text, int k, char* out, size_t size) {
  const char* p = text;
  const char* nl;
  size_t n;
  while (k-- > 0) {
    p = strchr(p, '\n');
    if (p == NULL) return 0;
    ++p;
  }
  nl = strchr(p, '\n');
  if (nl == NULL) return 0;
  n = (size_t)(nl - p);
  if (n >= size) n = size - 1;
  memcpy(out, p, n);
  out[n] = '\0';
  return 1;
}

/* splits a line on commas in place; returns the number of fields */
static int split(char* line, char** fields) {
  int n = 0;
  char* p = line;
  fields[n++] = p;
  while ((p = strchr(p, ',')) != NULL && n < MAX_FIELDS) {
    *p++ = '\0';
    fields[n++] = p;
  }
  return n;
}

static int column(char** header, int n, const char* name) {
  int i;
  for (i = 0; i < n; ++i)
    if (strcmp(header[i], name) == 0) return i;
  return -1;
}

/* reads the n numbers of the array `key` of the body `body` in a summary.json text */
static int summary_array(const char* json, const char* body, const char* key, double* out, int n) {
  char pat[256];
  const char* p;
  char* end;
  int i;
  snprintf(pat, sizeof pat, "\"name\": \"%s\"", body);
  p = strstr(json, "\"bodies\"");
  if (p == NULL || (p = strstr(p, pat)) == NULL) return 0;
  snprintf(pat, sizeof pat, "\"%s\"", key);
  if ((p = strstr(p, pat)) == NULL || (p = strchr(p, '[')) == NULL) return 0;
  ++p;
  for (i = 0; i < n; ++i) {
    out[i] = strtod(p, &end);
    if (end == p) return 0;
    p = end;
    while (*p == ',' || *p == ' ' || *p == '\n') ++p;
  }
  return 1;
}

struct progress_log {
  int calls;
  int64_t last_done;
  int64_t total;
  int64_t cancel_at; /* stop when runs_done reaches it (0: never) */
  int monotonic;
};

static int32_t on_progress(void* user, int64_t done, int64_t total, int64_t collisions) {
  struct progress_log* log = (struct progress_log*)user;
  ++log->calls;
  if (done != log->last_done + 1 || collisions < 0 || collisions > done) log->monotonic = 0;
  log->last_done = done;
  log->total = total;
  return (log->cancel_at > 0 && done >= log->cancel_at) ? 1 : 0;
}

static struct mast_mc_options mc_options(const char* out_dir, struct progress_log* log) {
  struct mast_mc_options o;
  memset(&o, 0, sizeof o);
  o.struct_size = (uint32_t)sizeof o;
  o.workers = 2;
  o.runs = RUNS;
  o.seed = SEED;
  o.out_dir = out_dir;
  o.progress = log != NULL ? on_progress : NULL;
  o.user = log;
  return o;
}

int main(void) {
  char err[2048];
  char cmd[4096];
  struct progress_log log;
  struct mast_mc_options o;
  struct mast_mc_result res;
  char *abi_csv, *cli_csv, *part_csv, *abi_json, *cli_json;
  int rc;

  /* fresh output directories (the test may run again in the same build directory) */
  rc = system("rm -rf mc_test_out_abi mc_test_out_cli mc_test_out_cancel mc_test_out_cancel2 "
              "mc_test_out_err mc_test_out_replay");
  CHECK(rc == 0);

  /* the batch run and `mast mc` with the same seed (and another worker count) */
  memset(&log, 0, sizeof log);
  log.monotonic = 1;
  o = mc_options("mc_test_out_abi", &log);
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, &res, err, sizeof err), MAST_OK);
  if (err[0] != '\0') fprintf(stderr, "%s\n", err);
  CHECK(res.runs_done == RUNS && res.runs_total == RUNS);
  CHECK(log.calls == RUNS && log.last_done == RUNS && log.total == RUNS && log.monotonic);
  snprintf(cmd, sizeof cmd,
           "\"%s\" mc \"%s\" --runs %d --seed %u --threads 1 --out mc_test_out_cli --quiet", MAST_CLI,
           MC_SCENARIO, RUNS, SEED);
  rc = system(cmd);
  CHECK(rc == 0);
  abi_csv = c_test_read_file("mc_test_out_abi/runs.csv");
  cli_csv = c_test_read_file("mc_test_out_cli/runs.csv");
  REQUIRE(abi_csv != NULL && cli_csv != NULL);
  CHECK(strcmp(abi_csv, cli_csv) == 0);
  abi_json = c_test_read_file("mc_test_out_abi/campaign.json");
  cli_json = c_test_read_file("mc_test_out_cli/campaign.json");
  REQUIRE(abi_json != NULL && cli_json != NULL);
  CHECK(strcmp(abi_json, cli_json) == 0);
  CHECK(file_exists("mc_test_out_abi/mc_summary.json"));

  /* cancelled by the callback after 2 runs: campaign.json, the header and rows 0, 1; no summary */
  memset(&log, 0, sizeof log);
  log.monotonic = 1;
  log.cancel_at = 2;
  o = mc_options("mc_test_out_cancel", &log);
  o.workers = 1;
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, &res, err, sizeof err), MAST_CANCELLED);
  CHECK(strstr(err, "cancelled") != NULL);
  CHECK(res.runs_done == 2 && log.calls == 2);
  part_csv = c_test_read_file("mc_test_out_cancel/runs.csv");
  REQUIRE(part_csv != NULL);
  {
    /* the first three lines of the full table, and nothing more */
    const char* p = abi_csv;
    int k;
    for (k = 0; k < 3; ++k) p = strchr(p, '\n') + 1;
    CHECK(strlen(part_csv) == (size_t)(p - abi_csv));
    CHECK(strncmp(part_csv, abi_csv, (size_t)(p - abi_csv)) == 0);
  }
  CHECK(!file_exists("mc_test_out_cancel/mc_summary.json"));
  CHECK(file_exists("mc_test_out_cancel/campaign.json"));
  free(part_csv);
  /* with 2 workers too */
  memset(&log, 0, sizeof log);
  log.monotonic = 1;
  log.cancel_at = 1;
  o = mc_options("mc_test_out_cancel2", &log);
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, &res, err, sizeof err), MAST_CANCELLED);
  CHECK(res.runs_done == 1);
  CHECK(!file_exists("mc_test_out_cancel2/mc_summary.json"));
  /* resume completes it to the same bytes */
  o = mc_options("mc_test_out_cancel", NULL);
  o.resume = 1;
  CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, &res, err, sizeof err), MAST_OK);
  CHECK(res.runs_done == RUNS);
  part_csv = c_test_read_file("mc_test_out_cancel/runs.csv");
  REQUIRE(part_csv != NULL);
  CHECK(strcmp(part_csv, abi_csv) == 0);
  CHECK(file_exists("mc_test_out_cancel/mc_summary.json"));
  free(part_csv);

  /* one draw: run K through mast_create_from_file_ex equals row K exactly */
  {
    char header_line[MAX_LINE], row_line[MAX_LINE];
    char *h[MAX_FIELDS], *r[MAX_FIELDS];
    int nh, nr, k, i, first_draw, n_draws;
    const int K = 3;
    struct mast_create_options co;
    mast_sim* sim = NULL;
    int32_t count = 0, npairs = 0;
    const char* name;
    double value, t;
    uint64_t seed = 0;
    REQUIRE(get_line(abi_csv, 0, header_line, sizeof header_line));
    REQUIRE(get_line(abi_csv, 1 + K, row_line, sizeof row_line));
    nh = split(header_line, h);
    nr = split(row_line, r);
    REQUIRE(nh == nr);
    memset(&co, 0, sizeof co);
    co.struct_size = (uint32_t)sizeof co;
    co.flags = MAST_CREATE_DISPERSED;
    co.seed = SEED;
    co.run = K;
    CHECK_STATUS(mast_create_from_file_ex(MC_SCENARIO, &co, &sim, err, sizeof err), MAST_OK);
    REQUIRE(sim != NULL);
    CHECK_STATUS(mast_run_seed(sim, &seed), MAST_OK);
    CHECK(seed == strtoull(r[1], NULL, 10));
    /* the drawn values: the header's names, the row's values, in order */
    first_draw = column(h, nh, "other_rejections") + 1;
    n_draws = column(h, nh, "any_geometry") - first_draw;
    CHECK_STATUS(mast_dispersion_count(sim, &count), MAST_OK);
    CHECK(count == n_draws && count == 13);
    for (k = 0; k < count && k < n_draws; ++k) {
      CHECK_STATUS(mast_dispersion(sim, k, &name, &value), MAST_OK);
      CHECK(strcmp(name, h[first_draw + k]) == 0);
      CHECK(value == strtod(r[first_draw + k], NULL));
    }
    CHECK_STATUS(mast_dispersion(sim, count, &name, &value), MAST_OUT_OF_RANGE);
    /* the run's summary: end time, pair minima, their times and flags */
    CHECK_STATUS(mast_advance_to(sim, 1e9), MAST_OK);
    CHECK_STATUS(mast_time(sim, &t), MAST_OK);
    CHECK(t == strtod(r[4], NULL));
    CHECK_STATUS(mast_pair_count(sim, &npairs), MAST_OK);
    REQUIRE(npairs == 3);
    for (i = 0; i < npairs; ++i) {
      struct mast_pair p;
      const char *na, *nb;
      char col[256];
      int c;
      CHECK_STATUS(mast_pair(sim, i, &p), MAST_OK);
      CHECK_STATUS(mast_body_name(sim, p.body_a, &na), MAST_OK);
      CHECK_STATUS(mast_body_name(sim, p.body_b, &nb), MAST_OK);
      snprintf(col, sizeof col, "%s/%s.min_surface_m", na, nb);
      c = column(h, nh, col);
      REQUIRE(c >= 0);
      REQUIRE(p.active == 1);
      CHECK(p.min_surface_m == strtod(r[c], NULL));
      CHECK(p.t_min_surface_s == strtod(r[c + 1], NULL));
      CHECK(p.flags == (uint32_t)strtoul(r[c + 2], NULL, 10));
    }
    /* the final states equal those of `mast replay DIR --run K` (summary.json) exactly */
    snprintf(cmd, sizeof cmd, "\"%s\" replay mc_test_out_cli --run %d --out mc_test_out_replay",
             MAST_CLI, K);
    CHECK(system(cmd) == 0);
    {
      char* summary = c_test_read_file("mc_test_out_replay/summary.json");
      int32_t nb = 0, bi, c;
      REQUIRE(summary != NULL);
      CHECK_STATUS(mast_body_count(sim, &nb), MAST_OK);
      for (bi = 0; bi < nb; ++bi) {
        struct mast_body_state bs;
        double pos[3], vel[3], quat[4];
        CHECK_STATUS(mast_body_name(sim, bi, &name), MAST_OK);
        CHECK_STATUS(mast_body_state(sim, bi, &bs), MAST_OK);
        REQUIRE(summary_array(summary, name, "pos_eci_m", pos, 3));
        REQUIRE(summary_array(summary, name, "vel_eci_mps", vel, 3));
        REQUIRE(summary_array(summary, name, "quat_body_to_eci_wxyz", quat, 4));
        for (c = 0; c < 3; ++c) {
          CHECK(bs.pos_eci_m[c] == pos[c]);
          CHECK(bs.vel_eci_mps[c] == vel[c]);
        }
        for (c = 0; c < 4; ++c) CHECK(bs.quat_body_to_eci_wxyz[c] == quat[c]);
      }
      free(summary);
    }
    /* reset keeps the draw */
    CHECK_STATUS(mast_reset(sim), MAST_OK);
    CHECK_STATUS(mast_dispersion_count(sim, &count), MAST_OK);
    CHECK(count == n_draws);
    mast_destroy(sim);
  }

  /* errors */
  {
    struct mast_create_options co;
    unsigned char big[64];
    mast_sim* sim = (mast_sim*)&co;
    CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, NULL, NULL, err, sizeof err), MAST_INVALID_ARGUMENT);
    o = mc_options("mc_test_out_err", NULL);
    o.struct_size = 8;
    CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, NULL, err, sizeof err), MAST_INVALID_ARGUMENT);
    CHECK(strstr(err, "struct_size") != NULL);
    o = mc_options("mc_test_out_err", NULL);
    o.runs = 0;
    CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, NULL, err, sizeof err), MAST_INVALID_ARGUMENT);
    o = mc_options(NULL, NULL);
    CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, NULL, err, sizeof err), MAST_INVALID_ARGUMENT);
    o = mc_options("mc_test_out_err", NULL);
    CHECK_STATUS(mast_mc_run_file("no/such/file.json", &o, NULL, err, sizeof err),
                 MAST_INVALID_SCENARIO);
    CHECK_STATUS(mast_mc_run_json(NULL, &o, NULL, err, sizeof err), MAST_INVALID_ARGUMENT);
    CHECK_STATUS(mast_mc_run_json("{", &o, NULL, err, sizeof err), MAST_INVALID_SCENARIO);
    /* --resume of another campaign (another seed) */
    o = mc_options("mc_test_out_abi", NULL);
    o.seed = SEED + 1;
    o.resume = 1;
    CHECK_STATUS(mast_mc_run_file(MC_SCENARIO, &o, NULL, err, sizeof err), MAST_IO_ERROR);
    CHECK(strstr(err, "different campaign") != NULL);

    memset(&co, 0, sizeof co);
    co.struct_size = 16;
    CHECK_STATUS(mast_create_from_file_ex(MC_SCENARIO, &co, &sim, err, sizeof err),
                 MAST_INVALID_ARGUMENT);
    CHECK(sim == NULL);
    co.struct_size = (uint32_t)sizeof co;
    co.flags = 64u;
    CHECK_STATUS(mast_create_from_file_ex(MC_SCENARIO, &co, &sim, err, sizeof err),
                 MAST_INVALID_ARGUMENT);
    co.flags = MAST_CREATE_DISPERSED;
    co.run = -1;
    CHECK_STATUS(mast_create_from_file_ex(MC_SCENARIO, &co, &sim, err, sizeof err),
                 MAST_INVALID_ARGUMENT);
    /* a struct from a "newer header": larger, its unknown tail zero is fine, non-zero is not */
    memset(big, 0, sizeof big);
    co.run = 1;
    co.struct_size = (uint32_t)sizeof big;
    memcpy(big, &co, sizeof co);
    CHECK_STATUS(mast_create_from_file_ex(MC_SCENARIO, (const struct mast_create_options*)(void*)big,
                                          &sim, err, sizeof err),
                 MAST_OK);
    mast_destroy(sim);
    sim = NULL;
    big[sizeof co + 3] = 1;
    CHECK_STATUS(mast_create_from_file_ex(MC_SCENARIO, (const struct mast_create_options*)(void*)big,
                                          &sim, err, sizeof err),
                 MAST_INVALID_ARGUMENT);
    CHECK(strstr(err, "newer") != NULL);
    /* NULL options: as mast_create_from_file, no draw */
    CHECK_STATUS(mast_create_from_file_ex(MC_SCENARIO, NULL, &sim, err, sizeof err), MAST_OK);
    {
      int32_t count = -1;
      uint64_t seed = 1;
      CHECK_STATUS(mast_dispersion_count(sim, &count), MAST_OK);
      CHECK(count == 0);
      CHECK_STATUS(mast_run_seed(sim, &seed), MAST_OK);
      CHECK(seed == 0);
      CHECK_STATUS(mast_dispersion_count(sim, NULL), MAST_INVALID_ARGUMENT);
    }
    mast_destroy(sim);
  }

  free(abi_csv);
  free(cli_csv);
  free(abi_json);
  free(cli_json);
  return c_test_done("mc_test");
}
