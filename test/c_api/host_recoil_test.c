/* Host-driven mode can carry the stage's recoil (issue 20 point 2): a host that flies
 * vega_ssms's upper stage with its own rigid-body model (point mass + J2 + J3 from
 * mast_environment, the upper composite from mast_body_mass, the AOCS's torque and thrust from
 * mast_aocs_command) and applies the reactions MAST reports (mast_host_reaction) at the end of
 * each of its steps gets the separation velocities of the free-running sim within 1 mm/s for
 * every payload. Without the reactions (a stage that does not recoil) they are off by up to
 * ~0.17 m/s (the 300 kg mini_sat), which the test also shows. */
#include <math.h>

#include "c_test.h"

#define VEGA MAST_SOURCE_DIR "/scenarios/vega_ssms.json"
#define MAX_BODIES 32

typedef struct vec3 {
  double x[3];
} vec3;

static void mat_vec(const double m[9], const double v[3], double out[3]) {
  int i;
  for (i = 0; i < 3; ++i) out[i] = m[3 * i] * v[0] + m[3 * i + 1] * v[1] + m[3 * i + 2] * v[2];
}
static void mat_t_vec(const double m[9], const double v[3], double out[3]) {
  int i;
  for (i = 0; i < 3; ++i) out[i] = m[i] * v[0] + m[3 + i] * v[1] + m[6 + i] * v[2];
}
static void cross(const double a[3], const double b[3], double out[3]) {
  const double c0 = a[1] * b[2] - a[2] * b[1], c1 = a[2] * b[0] - a[0] * b[2],
               c2 = a[0] * b[1] - a[1] * b[0];
  out[0] = c0;
  out[1] = c1;
  out[2] = c2;
}
/* body -> ECI rotation matrix of a unit quaternion (w, x, y, z) */
static void quat_to_mat(const double q[4], double m[9]) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  m[0] = 1 - 2 * (y * y + z * z);
  m[1] = 2 * (x * y - w * z);
  m[2] = 2 * (x * z + w * y);
  m[3] = 2 * (x * y + w * z);
  m[4] = 1 - 2 * (x * x + z * z);
  m[5] = 2 * (y * z - w * x);
  m[6] = 2 * (x * z - w * y);
  m[7] = 2 * (y * z + w * x);
  m[8] = 1 - 2 * (x * x + y * y);
}
static void inverse3(const double a[9], double inv[9]) {
  const double det = a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
                     a[2] * (a[3] * a[7] - a[4] * a[6]);
  inv[0] = (a[4] * a[8] - a[5] * a[7]) / det;
  inv[1] = (a[2] * a[7] - a[1] * a[8]) / det;
  inv[2] = (a[1] * a[5] - a[2] * a[4]) / det;
  inv[3] = (a[5] * a[6] - a[3] * a[8]) / det;
  inv[4] = (a[0] * a[8] - a[2] * a[6]) / det;
  inv[5] = (a[2] * a[3] - a[0] * a[5]) / det;
  inv[6] = (a[3] * a[7] - a[4] * a[6]) / det;
  inv[7] = (a[1] * a[6] - a[0] * a[7]) / det;
  inv[8] = (a[0] * a[4] - a[1] * a[3]) / det;
}

/* the host's own gravity model, from mast_environment: point mass, J2, J3 (zonal) */
static void gravity(const struct mast_environment* e, const double r[3], double a[3]) {
  const double rn = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  const double zr = r[2] / rn, zr2 = zr * zr, rr = e->earth_radius_m / rn;
  const double mu_r2 = e->mu_m3ps2 / (rn * rn);
  int i;
  for (i = 0; i < 3; ++i) a[i] = 0.0;
  if (e->gravity_model == MAST_GRAVITY_NONE) return;
  for (i = 0; i < 3; ++i) a[i] = -mu_r2 * r[i] / rn;
  if (e->gravity_model >= MAST_GRAVITY_J2) {
    const double k = -1.5 * e->j2 * mu_r2 * rr * rr;
    a[0] += k * (1.0 - 5.0 * zr2) * r[0] / rn;
    a[1] += k * (1.0 - 5.0 * zr2) * r[1] / rn;
    a[2] += k * (3.0 - 5.0 * zr2) * zr;
  }
  if (e->gravity_model >= MAST_GRAVITY_J3) {
    const double k = -0.5 * e->j3 * mu_r2 * rr * rr * rr;
    const double horiz = -5.0 * (7.0 * zr2 * zr - 3.0 * zr);
    const double vert = 3.0 * (10.0 * zr2 - (35.0 / 3.0) * zr2 * zr2 - 1.0);
    a[0] += k * horiz * r[0] / rn;
    a[1] += k * horiz * r[1] / rn;
    a[2] += k * vert;
  }
}

/* the host's model of the upper composite: the state of the upper stage's own CoG (as MAST
 * reports body 0), and the composite's mass properties in the stage's body axes */
typedef struct stage_model {
  double pos[3], vel[3], q[4], w[3];
  double mass, cog_b[3], inertia_b[9], inv_inertia_b[9];
  int32_t phase[MAX_BODIES];
} stage_model;

/* the composite's mass properties from MAST's bodies riding in it */
static void composite(mast_sim* sim, int32_t n, stage_model* m) {
  struct mast_body_state s0;
  double r0[9];
  int32_t i;
  int a, b;
  double d[MAX_BODIES][3], mass[MAX_BODIES], inert[MAX_BODIES][9];
  int rides[MAX_BODIES];
  CHECK_STATUS(mast_body_state(sim, 0, &s0), MAST_OK);
  quat_to_mat(s0.quat_body_to_eci_wxyz, r0);
  m->mass = 0.0;
  for (a = 0; a < 3; ++a) m->cog_b[a] = 0.0;
  for (i = 0; i < n; ++i) {
    struct mast_body_mass bm;
    struct mast_body_state s;
    double dp[3], ri[9], rel[9], tmp[9];
    CHECK_STATUS(mast_body_mass(sim, i, &bm), MAST_OK);
    m->phase[i] = bm.phase;
    /* a payload on its fixed joint is held rigidly until its release (mast.h) */
    rides[i] = bm.phase == MAST_PHASE_COMPOSITE || bm.phase == MAST_PHASE_JOINTED;
    if (!rides[i]) continue;
    CHECK_STATUS(mast_body_state(sim, i, &s), MAST_OK);
    for (a = 0; a < 3; ++a) dp[a] = s.pos_eci_m[a] - s0.pos_eci_m[a];
    mat_t_vec(r0, dp, d[i]);
    /* inertia in the stage's axes: rel I rel^T, rel = R0^T Ri */
    quat_to_mat(s.quat_body_to_eci_wxyz, ri);
    for (a = 0; a < 3; ++a)
      for (b = 0; b < 3; ++b)
        rel[3 * a + b] = r0[a] * ri[b] + r0[3 + a] * ri[3 + b] + r0[6 + a] * ri[6 + b];
    for (a = 0; a < 3; ++a)
      for (b = 0; b < 3; ++b)
        tmp[3 * a + b] = rel[3 * a] * bm.inertia_cog_body_kgm2[b] +
                         rel[3 * a + 1] * bm.inertia_cog_body_kgm2[3 + b] +
                         rel[3 * a + 2] * bm.inertia_cog_body_kgm2[6 + b];
    for (a = 0; a < 3; ++a)
      for (b = 0; b < 3; ++b)
        inert[i][3 * a + b] =
            tmp[3 * a] * rel[3 * b] + tmp[3 * a + 1] * rel[3 * b + 1] + tmp[3 * a + 2] * rel[3 * b + 2];
    mass[i] = bm.mass_kg;
    m->mass += bm.mass_kg;
    for (a = 0; a < 3; ++a) m->cog_b[a] += bm.mass_kg * d[i][a];
  }
  for (a = 0; a < 3; ++a) m->cog_b[a] /= m->mass;
  for (a = 0; a < 9; ++a) m->inertia_b[a] = 0.0;
  for (i = 0; i < n; ++i) {
    double e[3], e2;
    if (!rides[i]) continue;
    for (a = 0; a < 3; ++a) e[a] = d[i][a] - m->cog_b[a];
    e2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
    for (a = 0; a < 3; ++a)
      for (b = 0; b < 3; ++b)
        m->inertia_b[3 * a + b] += inert[i][3 * a + b] + mass[i] * ((a == b ? e2 : 0.0) - e[a] * e[b]);
  }
  inverse3(m->inertia_b, m->inv_inertia_b);
}

/* the composite's state (CoG position, velocity; attitude; body rates) for RK4 */
typedef struct cstate {
  double r[3], v[3], q[4], w[3];
} cstate;

static void deriv(const struct mast_environment* env, const stage_model* m, const cstate* s,
                  const double torque_b[3], const double force_eci[3], cstate* ds) {
  double iw[3], gyro[3], rhs[3];
  int a;
  gravity(env, s->r, ds->v);
  for (a = 0; a < 3; ++a) {
    ds->r[a] = s->v[a];
    ds->v[a] += force_eci[a] / m->mass;
  }
  /* q' = q (0, w) / 2 */
  ds->q[0] = -0.5 * (s->q[1] * s->w[0] + s->q[2] * s->w[1] + s->q[3] * s->w[2]);
  ds->q[1] = 0.5 * (s->q[0] * s->w[0] + s->q[2] * s->w[2] - s->q[3] * s->w[1]);
  ds->q[2] = 0.5 * (s->q[0] * s->w[1] + s->q[3] * s->w[0] - s->q[1] * s->w[2]);
  ds->q[3] = 0.5 * (s->q[0] * s->w[2] + s->q[1] * s->w[1] - s->q[2] * s->w[0]);
  /* I w' = tau - w x I w */
  mat_vec(m->inertia_b, s->w, iw);
  cross(s->w, iw, gyro);
  for (a = 0; a < 3; ++a) rhs[a] = torque_b[a] - gyro[a];
  mat_vec(m->inv_inertia_b, rhs, ds->w);
}

static void axpy(const cstate* s, double h, const cstate* d, cstate* out) {
  int a;
  for (a = 0; a < 3; ++a) {
    out->r[a] = s->r[a] + h * d->r[a];
    out->v[a] = s->v[a] + h * d->v[a];
    out->w[a] = s->w[a] + h * d->w[a];
  }
  for (a = 0; a < 4; ++a) out->q[a] = s->q[a] + h * d->q[a];
}

/* the composite's state from the stage's, and back */
static void to_composite(const stage_model* m, cstate* c) {
  double r[9], arm[3], w_eci[3], wa[3];
  int a;
  quat_to_mat(m->q, r);
  mat_vec(r, m->cog_b, arm);
  mat_vec(r, m->w, w_eci);
  cross(w_eci, arm, wa);
  for (a = 0; a < 3; ++a) {
    c->r[a] = m->pos[a] + arm[a];
    c->v[a] = m->vel[a] + wa[a];
    c->w[a] = m->w[a];
  }
  for (a = 0; a < 4; ++a) c->q[a] = m->q[a];
}
static void from_composite(stage_model* m, const cstate* c) {
  double r[9], arm[3], w_eci[3], wa[3], qn;
  int a;
  qn = sqrt(c->q[0] * c->q[0] + c->q[1] * c->q[1] + c->q[2] * c->q[2] + c->q[3] * c->q[3]);
  for (a = 0; a < 4; ++a) m->q[a] = c->q[a] / qn;
  for (a = 0; a < 3; ++a) m->w[a] = c->w[a];
  quat_to_mat(m->q, r);
  mat_vec(r, m->cog_b, arm);
  mat_vec(r, m->w, w_eci);
  cross(w_eci, arm, wa);
  for (a = 0; a < 3; ++a) {
    m->pos[a] = c->r[a] - arm[a];
    m->vel[a] = c->v[a] - wa[a];
  }
}

/* one host step of the composite: RK4 under gravity, the AOCS's torque and thrust (held) */
static void propagate(const struct mast_environment* env, stage_model* m, double h,
                      const double torque_b[3], const double force_eci[3]) {
  cstate s, k1, k2, k3, k4, tmp;
  int a;
  to_composite(m, &s);
  deriv(env, m, &s, torque_b, force_eci, &k1);
  axpy(&s, 0.5 * h, &k1, &tmp);
  deriv(env, m, &tmp, torque_b, force_eci, &k2);
  axpy(&s, 0.5 * h, &k2, &tmp);
  deriv(env, m, &tmp, torque_b, force_eci, &k3);
  axpy(&s, h, &k3, &tmp);
  deriv(env, m, &tmp, torque_b, force_eci, &k4);
  for (a = 0; a < 3; ++a) {
    s.r[a] += h / 6.0 * (k1.r[a] + 2 * k2.r[a] + 2 * k3.r[a] + k4.r[a]);
    s.v[a] += h / 6.0 * (k1.v[a] + 2 * k2.v[a] + 2 * k3.v[a] + k4.v[a]);
    s.w[a] += h / 6.0 * (k1.w[a] + 2 * k2.w[a] + 2 * k3.w[a] + k4.w[a]);
  }
  for (a = 0; a < 4; ++a) s.q[a] += h / 6.0 * (k1.q[a] + 2 * k2.q[a] + 2 * k3.q[a] + k4.q[a]);
  from_composite(m, &s);
}

/* the reported impulses, applied at once to the composite (at the end of the host step) */
static void apply_impulse(stage_model* m, const struct mast_host_reaction* r) {
  cstate c;
  double r0[9], arm[3], j[3], l[3], l_c[3], lb[3], dw[3], tmp[3];
  int a;
  to_composite(m, &c);
  quat_to_mat(m->q, r0);
  for (a = 0; a < 3; ++a) {
    j[a] = r->impulse_eci_ns[a] + r->drag_impulse_eci_ns[a];
    c.v[a] += j[a] / m->mass;
    /* about the composite's CoG: L_stage + (p_stage - p_composite) x J_reaction */
    arm[a] = m->pos[a] - c.r[a];
    l[a] = r->angular_impulse_eci_nms[a];
  }
  cross(arm, r->impulse_eci_ns, tmp);
  for (a = 0; a < 3; ++a) l_c[a] = l[a] + tmp[a];
  mat_t_vec(r0, l_c, lb);
  mat_vec(m->inv_inertia_b, lb, dw);
  for (a = 0; a < 3; ++a) c.w[a] += dw[a];
  from_composite(m, &c);
}

typedef struct result {
  int32_t n;
  int32_t body[MAX_BODIES];
  double vel[MAX_BODIES][3];
} result;

static void separations(mast_sim* sim, result* out) {
  int32_t k;
  CHECK_STATUS(mast_separation_count(sim, &out->n), MAST_OK);
  REQUIRE(out->n <= MAX_BODIES);
  for (k = 0; k < out->n; ++k) {
    struct mast_separation s;
    CHECK_STATUS(mast_separation(sim, k, &s), MAST_OK);
    out->body[k] = s.body;
    memcpy(out->vel[k], s.rel_vel_eci_mps, sizeof out->vel[k]);
  }
}

/* the host loop; recoil = 0 leaves the reactions out (the stage does not recoil) */
static void host_run(int recoil, result* out, double* t_final) {
  char err[2048];
  struct mast_create_options co;
  struct mast_environment env;
  struct mast_body_state s;
  stage_model m;
  mast_sim* sim = NULL;
  int32_t n = 0, i, finished = 0;
  double t = 0.0, t_end = 0.0;
  long steps = 0;
  memset(&co, 0, sizeof co);
  co.struct_size = (uint32_t)sizeof co;
  co.flags = MAST_CREATE_HOST_DRIVEN;
  CHECK_STATUS(mast_create_from_file_ex(VEGA, &co, &sim, err, sizeof err), MAST_OK);
  REQUIRE(sim != NULL);
  CHECK_STATUS(mast_environment(sim, &env), MAST_OK);
  CHECK(env.gravity_model == MAST_GRAVITY_J3 && env.mu_m3ps2 == 3.986004418e14);
  CHECK_STATUS(mast_end_time(sim, &t_end), MAST_OK);
  CHECK_STATUS(mast_body_count(sim, &n), MAST_OK);
  REQUIRE(n <= MAX_BODIES);
  CHECK_STATUS(mast_body_state(sim, 0, &s), MAST_OK);
  memcpy(m.pos, s.pos_eci_m, sizeof m.pos);
  memcpy(m.vel, s.vel_eci_mps, sizeof m.vel);
  memcpy(m.q, s.quat_body_to_eci_wxyz, sizeof m.q);
  memcpy(m.w, s.rate_body_radps, sizeof m.w);
  composite(sim, n, &m);
  while (!finished && t < t_end) {
    struct mast_aocs_command cmd;
    struct mast_host_reaction r;
    int fine = 0;
    double t_next;
    for (i = 1; i < n; ++i)
      if (m.phase[i] == MAST_PHASE_JOINTED || m.phase[i] == MAST_PHASE_RELEASED) fine = 1;
    /* 1 ms steps (on the ms grid) while payloads are jointed or released, else 1 s (the AOCS
     * ticks at 1 Hz: its torque is held over each step); the steps end on a burn's end */
    if (fine)
      t_next = (floor(t * 1000.0 + 1e-6) + 1.0) / 1000.0;
    else
      t_next = floor(t + 1e-9) + 1.0;
    CHECK_STATUS(mast_aocs_command(sim, &cmd), MAST_OK);
    if (cmd.t_burn_end_s > t && cmd.t_burn_end_s < t_next) t_next = cmd.t_burn_end_s;
    if (t_next > t_end) t_next = t_end;
    propagate(&env, &m, t_next - t, cmd.torque_body_nm, cmd.thrust_eci_n);
    memcpy(s.pos_eci_m, m.pos, sizeof m.pos);
    memcpy(s.vel_eci_mps, m.vel, sizeof m.vel);
    memcpy(s.quat_body_to_eci_wxyz, m.q, sizeof m.q);
    memcpy(s.rate_body_radps, m.w, sizeof m.w);
    {
      mast_status st = mast_set_upper_stage_state(sim, t_next, &s);
      if (st == MAST_OK) st = mast_advance_to(sim, t_next);
      if (st != MAST_OK) {
        fprintf(stderr, "host step to %.6f s: %s: %s\n", t_next, mast_status_name(st),
                mast_errmsg(sim));
        CHECK(0);
        break;
      }
    }
    t = t_next;
    CHECK_STATUS(mast_host_reaction(sim, &r), MAST_OK);
    if (recoil) apply_impulse(&m, &r);
    /* a payload that left the composite: its mass properties change (the stage's motion does
     * not: the composite is rigid) */
    for (i = 1; i < n; ++i) {
      struct mast_body_mass bm;
      CHECK_STATUS(mast_body_mass(sim, i, &bm), MAST_OK);
      if (bm.phase != m.phase[i]) {
        if (m.phase[i] == MAST_PHASE_COMPOSITE || m.phase[i] == MAST_PHASE_JOINTED) {
          composite(sim, n, &m);
          break;
        }
        m.phase[i] = bm.phase;
      }
    }
    CHECK_STATUS(mast_finished(sim, &finished), MAST_OK);
    ++steps;
  }
  printf("host loop (%s): %ld host steps to t = %.1f s\n", recoil ? "with the reactions" : "no recoil",
         steps, t);
  *t_final = t;
  separations(sim, out);
  mast_destroy(sim);
}

int main(void) {
  char err[2048];
  mast_sim* free_sim = NULL;
  result ref, host, stiff;
  double t_end = 0.0, t_host = 0.0, worst = 0.0, worst_stiff = 0.0;
  int32_t k, j;
  CHECK_STATUS(mast_create_from_file(VEGA, &free_sim, err, sizeof err), MAST_OK);
  REQUIRE(free_sim != NULL);
  CHECK_STATUS(mast_end_time(free_sim, &t_end), MAST_OK);
  CHECK_STATUS(mast_advance_to(free_sim, t_end), MAST_OK);
  separations(free_sim, &ref);
  mast_destroy(free_sim);
  REQUIRE(ref.n >= 20);

  host_run(1, &host, &t_host);
  host_run(0, &stiff, &t_host);
  CHECK(host.n == ref.n && stiff.n == ref.n);
  for (k = 0; k < ref.n && k < host.n && k < stiff.n; ++k) {
    double d = 0.0, e = 0.0;
    CHECK(host.body[k] == ref.body[k]);
    for (j = 0; j < 3; ++j) {
      d += (host.vel[k][j] - ref.vel[k][j]) * (host.vel[k][j] - ref.vel[k][j]);
      e += (stiff.vel[k][j] - ref.vel[k][j]) * (stiff.vel[k][j] - ref.vel[k][j]);
    }
    d = sqrt(d);
    e = sqrt(e);
    printf("body %2d: separation velocity off by %.3g m/s with the reactions, %.3g m/s without\n",
           ref.body[k], d, e);
    if (d > worst) worst = d;
    if (e > worst_stiff) worst_stiff = e;
  }
  printf("worst: %.3g m/s with the reactions, %.3g m/s without\n", worst, worst_stiff);
  CHECK(worst <= 1e-3);
  /* the test can fail: without the recoil the velocities are far off */
  CHECK(worst_stiff > 1e-2);
  return c_test_done("host_recoil_test");
}
