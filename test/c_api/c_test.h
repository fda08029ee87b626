/* Minimal checks for the C API tests (C99). */
#ifndef MAST_C_TEST_H
#define MAST_C_TEST_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mast/mast.h"

static int c_test_failures = 0;

#define CHECK(cond)                                                        \
  do {                                                                     \
    if (!(cond)) {                                                         \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      ++c_test_failures;                                                   \
    }                                                                      \
  } while (0)

#define CHECK_STATUS(expr, expected)                                            \
  do {                                                                          \
    mast_status st_ = (expr);                                                   \
    if (st_ != (expected)) {                                                    \
      fprintf(stderr, "%s:%d: %s returned %s, expected %s\n", __FILE__, __LINE__, #expr, \
              mast_status_name(st_), mast_status_name(expected));               \
      ++c_test_failures;                                                        \
    }                                                                           \
  } while (0)

#define REQUIRE(cond)                                                      \
  do {                                                                     \
    if (!(cond)) {                                                         \
      fprintf(stderr, "%s:%d: REQUIRE failed: %s\n", __FILE__, __LINE__, #cond); \
      exit(1);                                                             \
    }                                                                      \
  } while (0)

/* the whole text of a file (malloc'd, NUL-terminated), or NULL */
static inline char* c_test_read_file(const char* path) {
  FILE* f = fopen(path, "rb");
  long n;
  char* buf;
  if (f == NULL) return NULL;
  fseek(f, 0, SEEK_END);
  n = ftell(f);
  fseek(f, 0, SEEK_SET);
  buf = (char*)malloc((size_t)n + 1);
  if (buf != NULL && fread(buf, 1, (size_t)n, f) != (size_t)n) {
    free(buf);
    buf = NULL;
  }
  if (buf != NULL) buf[n] = '\0';
  fclose(f);
  return buf;
}

#define DEMO_SCENARIO MAST_SOURCE_DIR "/scenarios/separation_demo.json"
#define COLLISION_SCENARIO MAST_SOURCE_DIR "/scenarios/collision_case.json"

static int c_test_done(const char* name) {
  if (c_test_failures == 0) {
    printf("%s: all checks passed\n", name);
    return 0;
  }
  fprintf(stderr, "%s: %d checks failed\n", name, c_test_failures);
  return 1;
}

#endif
