/*
 * mast.h -- the C ABI of MAST, the satellite-separation simulation engine.
 *
 * A host (a flight dynamics tool, a script through ctypes) embeds the engine through this
 * header only: C99, fixed-width integers and doubles, no C++, ODE, Eigen or JSON types.
 *
 * Conventions (in the manner of SQLite and MuJoCo):
 * - A simulation is an opaque handle, mast_sim, made by mast_create_from_json or
 *   mast_create_from_file and released by mast_destroy (mast_destroy(NULL) is a no-op).
 * - Every call returns a mast_status. The values of mast_status are fixed forever; new codes
 *   are appended and a value is never reused.
 * - After a failed call, mast_errmsg(sim) returns its message. The message is valid until the
 *   next call on the same handle. A successful call leaves an empty message.
 * - Output structs are allocated by the caller. A struct never changes once released: new
 *   fields come in a new struct and a new function with a _v2 suffix. They have no typedef:
 *   each is named as the function that fills it (as struct stat and stat()), so declare
 *   `struct mast_body_state s; mast_body_state(sim, 0, &s);`.
 * - Units and frames are in the names: _m, _mps, _s, _n (N), _nm (N m), _radps; _eci is the
 *   Earth-centred inertial frame, _body the body's own axes, _lvlh the local vertical local
 *   horizontal frame of the upper stage (x along-track, y negative orbit normal, z to the
 *   Earth's centre).
 * - Bodies are numbered 0 .. count-1: 0 is the upper stage (with its dispensers), then the
 *   payloads in scenario order.
 * - After a numerical failure (a NaN or a runaway state found while stepping) the call that
 *   found it returns MAST_NUMERICAL_FAILURE and the sim stays failed: calls that advance or
 *   command it (mast_step, mast_advance_to, mast_separate_now, mast_apply_host_force,
 *   mast_set_upper_stage_state) return MAST_FAILED_STATE until mast_reset. Queries still
 *   answer, with the state at the failure.
 * - No C++ exception crosses this interface.
 *
 * Thread safety: a mast_sim is used by one thread at a time (calls on one handle are not
 * synchronised). Different handles on different threads at once are safe: they share no
 * mutable state (each sim's ODE world steps with its own threading implementation). The
 * version functions may be called from any thread at any time.
 */
#ifndef MAST_MAST_H
#define MAST_MAST_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#define MAST_API __declspec(dllexport)
#elif defined(__GNUC__)
#define MAST_API __attribute__((visibility("default")))
#else
#define MAST_API
#endif

#ifdef __cplusplus
extern "C" {
#endif
#if defined(__cplusplus) && defined(__GNUC__)
/* a function named as its output struct is fine (struct stat and stat()); C++ -Wshadow says
 * it hides the struct's constructor */
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
#endif

/* --- version ------------------------------------------------------------------------------ */

/* The version this header belongs to: major * 10000 + minor * 100 + patch. Compare it with
 * mast_version_number() at run time to detect a header/library mismatch. */
#define MAST_VERSION_NUMBER 300
#define MAST_VERSION_TEXT "0.3.0"

/* History: 0.1.0 the first ABI; 0.2.0 added create options (a Monte Carlo draw, host-driven
 * mode: mast_create_from_json_ex, mast_create_from_file_ex, mast_dispersion_count,
 * mast_dispersion, mast_run_seed, mast_set_upper_stage_state, mast_host_driven), batch Monte
 * Carlo (mast_mc_run_file, mast_mc_run_json) and the status codes 9, 10, 11; 0.3.0 appended
 * flags to mast_mc_options (MAST_MC_THREADS: worker threads). A minor version
 * only adds; a function, struct or enum value of an older minor version never changes. */

/* The library's version number, major * 10000 + minor * 100 + patch (e.g. 200 for 0.2.0). */
MAST_API int32_t mast_version_number(void);
/* The library's version as text, "major.minor.patch"; a static string. */
MAST_API const char* mast_version_string(void);

/* --- status codes ------------------------------------------------------------------------- */

typedef enum mast_status {
  /* Success. */
  MAST_OK = 0,
  /* An internal error (an exception of the engine, out of memory). */
  MAST_ERROR = 1,
  /* A NULL pointer, a non-finite number, a negative count, a zero buffer size. */
  MAST_INVALID_ARGUMENT = 2,
  /* The scenario does not load: unreadable file, bad JSON, a rule broken. */
  MAST_INVALID_SCENARIO = 3,
  /* Stepping found a NaN, an infinity or a runaway state; the sim is now failed. */
  MAST_NUMERICAL_FAILURE = 4,
  /* No body with that name. */
  MAST_NOT_FOUND = 5,
  /* An index outside 0 .. count-1, or a time before the current time. */
  MAST_OUT_OF_RANGE = 6,
  /* The sim failed numerically earlier; only mast_reset (or queries) until then. */
  MAST_FAILED_STATE = 7,
  /* A separation was commanded for a body that is not an attached payload. */
  MAST_NOT_ATTACHED = 8,
  /* The call does not fit the sim's mode: mast_set_upper_stage_state outside host-driven mode,
   * a host force on the prescribed upper stage. (0.2.0) */
  MAST_WRONG_MODE = 9,
  /* The progress callback asked a batch Monte Carlo run to stop. (0.2.0) */
  MAST_CANCELLED = 10,
  /* A file or directory could not be written or read (batch Monte Carlo output). (0.2.0) */
  MAST_IO_ERROR = 11
} mast_status;

/* The name of a status code ("MAST_OK", ...); a static string, "MAST_UNKNOWN" for others. */
MAST_API const char* mast_status_name(mast_status status);

/* --- lifecycle ---------------------------------------------------------------------------- */

/* The opaque simulation handle. */
typedef struct mast_sim mast_sim;

/* Loads a scenario from JSON text (schema v1, scenarios/SCHEMA.md) and assembles it at
 * t = 0. Files the scenario names are resolved from the working directory.
 * @param json_text NUL-terminated JSON text.
 * @param out Receives the new handle on success, NULL on failure.
 * @param errbuf On failure, receives every diagnostic, one "json/path: message" per line,
 *        NUL-terminated and truncated to errbuf_size - 1 characters. May be NULL (then
 *        errbuf_size is ignored). Set to "" on success.
 * @param errbuf_size Size of errbuf in bytes.
 * @return MAST_OK, MAST_INVALID_ARGUMENT, MAST_INVALID_SCENARIO, MAST_NUMERICAL_FAILURE (the
 *         initial state is not finite), MAST_ERROR. */
MAST_API mast_status mast_create_from_json(const char* json_text, mast_sim** out, char* errbuf,
                                           size_t errbuf_size);
/* Loads a scenario file (files it names are resolved from its folder); as
 * mast_create_from_json otherwise. */
MAST_API mast_status mast_create_from_file(const char* path, mast_sim** out, char* errbuf,
                                           size_t errbuf_size);
/* Options of mast_create_from_json_ex and mast_create_from_file_ex (0.2.0). The caller
 * allocates it, zeroes it (memset or = {0}) and sets struct_size = sizeof(struct
 * mast_create_options): a later minor version may append fields, and the library reads only
 * the struct_size bytes it is given (a struct from a newer header with non-zero fields this
 * library does not know is refused with MAST_INVALID_ARGUMENT). */
struct mast_create_options {
  /* sizeof(struct mast_create_options); at least the 0.2.0 size (24 bytes). */
  uint32_t struct_size;
  /* MAST_CREATE_* bits. */
  uint32_t flags;
  /* MAST_CREATE_DISPERSED: the campaign seed and the run index (>= 0). The sim is then run
   * `run` of `mast mc SCENARIO --seed seed`: the same draw, the same results (its summary
   * equals that run's row of runs.csv). */
  uint64_t seed;
  int64_t run;
};
/* Apply the scenario's dispersions, drawn for (seed, run) as by `mast mc`. */
#define MAST_CREATE_DISPERSED 1u
/* Host-driven mode: the host prescribes the upper stage's state (mast_set_upper_stage_state)
 * and MAST computes the payloads relative to it. */
#define MAST_CREATE_HOST_DRIVEN 2u

/* mast_create_from_json with options (NULL options = mast_create_from_json). A draw that keeps
 * breaking its rules is MAST_INVALID_SCENARIO with the message. */
MAST_API mast_status mast_create_from_json_ex(const char* json_text,
                                              const struct mast_create_options* options,
                                              mast_sim** out, char* errbuf, size_t errbuf_size);
/* mast_create_from_file with options. */
MAST_API mast_status mast_create_from_file_ex(const char* path,
                                              const struct mast_create_options* options,
                                              mast_sim** out, char* errbuf, size_t errbuf_size);
/* The number of dispersed values of the sim's draw (0 without MAST_CREATE_DISPERSED). */
MAST_API mast_status mast_dispersion_count(const mast_sim* sim, int32_t* count);
/* Dispersed value k (0 .. count-1) in draw order: its name as in the runs.csv header
 * ("sat_a.mass_kg", "upper_stage.attitude_deg.x", ...; valid until the sim is destroyed) and
 * the value drawn, in the unit of its name. Either output may be NULL. */
MAST_API mast_status mast_dispersion(const mast_sim* sim, int32_t k, const char** name,
                                     double* value);
/* The run's own seed (runs.csv column `seed`), 0 without MAST_CREATE_DISPERSED. */
MAST_API mast_status mast_run_seed(const mast_sim* sim, uint64_t* seed);

/* Releases a handle and everything it owns. NULL is a harmless no-op. */
MAST_API void mast_destroy(mast_sim* sim);
/* The message of the last failed call on this handle, "" after a successful one. Valid until
 * the next call on the handle. For sim == NULL a static "sim is NULL". */
MAST_API const char* mast_errmsg(const mast_sim* sim);

/* --- stepping ----------------------------------------------------------------------------- */

/* Back to t = 0, as just created; clears a failed state, the events, the event cursor and any
 * pending host load. */
MAST_API mast_status mast_reset(mast_sim* sim);
/* Takes n steps of the scenario's multi-rate policy (coast steps, separation steps, exact
 * stops on events and outputs). Stops early, with MAST_OK, at the end time or when a
 * collision stops the run (see mast_finished).
 * @param n Number of steps, >= 0. Usually 1 for a host driving the loop. */
MAST_API mast_status mast_step(mast_sim* sim, int32_t n);
/* Steps until t_s, landing exactly on it (t_s is clamped to the scenario's end time); stops
 * early if a collision stops the run.
 * @param t_s Target time, s since the scenario start; finite and >= the current time. */
MAST_API mast_status mast_advance_to(mast_sim* sim, double t_s);
/* The simulation time, s since the scenario start. */
MAST_API mast_status mast_time(const mast_sim* sim, double* t_s);
/* The scenario's end time, s. */
MAST_API mast_status mast_end_time(const mast_sim* sim, double* t_end_s);
/* *finished = 1 at the end time or after a collision stopped the run, else 0. */
MAST_API mast_status mast_finished(const mast_sim* sim, int32_t* finished);
/* *stopped = 1 when a geometric collision stopped the run, else 0. */
MAST_API mast_status mast_stopped_by_collision(const mast_sim* sim, int32_t* stopped);

/* --- bodies ------------------------------------------------------------------------------- */

/* Number of bodies (the upper stage and the payloads). */
MAST_API mast_status mast_body_count(const mast_sim* sim, int32_t* count);
/* The index of the body with this name (exact match), or MAST_NOT_FOUND. */
MAST_API mast_status mast_body_index(const mast_sim* sim, const char* name, int32_t* index);
/* The name of body index; *name is valid until the sim is destroyed. */
MAST_API mast_status mast_body_name(const mast_sim* sim, int32_t index, const char** name);

/* The absolute state of a body's CoG. */
struct mast_body_state {
  /* CoG position, ECI, m. */
  double pos_eci_m[3];
  /* CoG velocity, ECI, m/s. */
  double vel_eci_mps[3];
  /* Orientation body -> ECI as a unit quaternion in the order (w, x, y, z), w the scalar
   * part: v_eci = q v_body q*. */
  double quat_body_to_eci_wxyz[4];
  /* Angular velocity wrt ECI, body axes, rad/s. */
  double rate_body_radps[3];
};

/* The state of body index now (also while attached: then it moves with the composite). */
MAST_API mast_status mast_body_state(const mast_sim* sim, int32_t index, struct mast_body_state* out);

/* The state of a body's CoG relative to the upper stage's CoG, in the upper stage's LVLH
 * frame (defined by the upper stage's CoG position and velocity). */
struct mast_body_state_lvlh {
  /* Position of the body's CoG minus the upper stage's, LVLH axes, m. */
  double pos_lvlh_m[3];
  /* Velocity as seen in the rotating LVLH frame (d/dt in LVLH of pos_lvlh_m), LVLH axes,
   * m/s: C^T (v_rel - w_lvlh x r_rel) with C the LVLH -> ECI matrix. */
  double vel_lvlh_mps[3];
};

/* The state of body index relative to the upper stage in its LVLH frame (zero for index 0). */
MAST_API mast_status mast_body_state_lvlh(const mast_sim* sim, int32_t index,
                                          struct mast_body_state_lvlh* out);

/* --- events ------------------------------------------------------------------------------- */

/* Event kinds; values fixed forever. */
typedef enum mast_event_kind {
  MAST_EVENT_SEPARATION_COMMAND = 0,
  MAST_EVENT_JOINT_DESTROYED = 1,
  MAST_EVENT_ACTUATOR_START = 2,
  MAST_EVENT_ACTUATOR_END = 3,
  MAST_EVENT_RAIL_EXIT = 4,
  MAST_EVENT_FREE_FLIGHT = 5,
  MAST_EVENT_ATTITUDE_MODE = 6,
  MAST_EVENT_MANOEUVRE_START = 7,
  MAST_EVENT_MANOEUVRE_END = 8,
  MAST_EVENT_COLLISION = 9
} mast_event_kind;

struct mast_event {
  /* Simulation time, s. */
  double t_s;
  /* A mast_event_kind. */
  int32_t kind;
  /* The body the event is about, and the other body involved or -1. */
  int32_t body;
  int32_t other;
  /* The kind's name as in events.csv ("separation", ...); a static string. */
  const char* kind_name;
  /* Free text with numbers and units; valid until the next mast_step, mast_advance_to,
   * mast_separate_now, mast_reset or mast_destroy on the handle. */
  const char* detail;
};

/* Number of events so far. Events are appended in time order; mast_reset clears them. */
MAST_API mast_status mast_event_count(const mast_sim* sim, int32_t* count);
/* Event k (0 .. count-1). */
MAST_API mast_status mast_event(const mast_sim* sim, int32_t k, struct mast_event* out);
/* Events since the last call: the next event not yet returned by this function (a cursor per
 * handle, back to the first event on mast_reset). *got = 1 with *out set, or 0 when there is
 * none yet. */
MAST_API mast_status mast_next_event(mast_sim* sim, struct mast_event* out, int32_t* got);

/* --- separations -------------------------------------------------------------------------- */

/* The outcome of one payload's separation, fixed when the payload becomes free. */
struct mast_separation {
  int32_t body;
  int32_t reserved;
  double t_command_s;
  double t_release_s;
  double t_free_s;
  /* Rail exit time (CubeSats; 0 otherwise), s. */
  double t_rail_exit_s;
  /* Velocity of the payload's CoG relative to the upper stage's CoG, ECI axes, m/s. */
  double rel_vel_eci_mps[3];
  /* The same in the attachment frame (z = outward normal), m/s. */
  double rel_vel_attachment_mps[3];
  /* Tip-off rates: payload rates wrt ECI, body axes, rad/s. */
  double rate_body_radps[3];
  /* Payload rates relative to the upper stage's, payload body axes, rad/s. */
  double rate_rel_body_radps[3];
  /* Distance between the interface point and the attachment point at release, m. */
  double attachment_drift_m;
};

/* Number of completed separations so far. */
MAST_API mast_status mast_separation_count(const mast_sim* sim, int32_t* count);
/* Separation k (0 .. count-1), in the order they completed. */
MAST_API mast_status mast_separation(const mast_sim* sim, int32_t k, struct mast_separation* out);

/* --- clearance pairs ---------------------------------------------------------------------- */

/* Collision flag bits of mast_pair.flags (values fixed forever). */
#define MAST_FLAG_GEOMETRY 1u         /* surface distance at or below the threshold */
#define MAST_FLAG_CONSTANT_SPHERES 2u /* CoG distance below the sum of the sphere radii */
#define MAST_FLAG_GROWING_SPHERES 4u  /* CoG distance below the radii grown since separation */
#define MAST_FLAG_FLYBY 8u            /* range rate turned positive below the fly-by distance */

struct mast_pair {
  /* The two bodies (a < b). */
  int32_t body_a;
  int32_t body_b;
  /* 1 once monitoring started (the first of the two separated). */
  int32_t active;
  /* MAST_FLAG_* bits raised so far. */
  uint32_t flags;
  /* Latest CoG distance, m (+inf while inactive). */
  double cog_distance_m;
  /* Latest surface distance, m (+inf while inactive); exact (GJK) when surface_exact. */
  double surface_distance_m;
  int32_t surface_exact;
  int32_t reserved;
  /* Latest range rate (d/dt of the CoG distance), m/s. */
  double range_rate_mps;
  /* Minimum surface distance over the run and its time, m, s. */
  double min_surface_m;
  double t_min_surface_s;
  /* Minimum CoG distance over the run and its time, m, s. */
  double min_cog_m;
  double t_min_cog_s;
};

/* Number of monitored pairs (every pair of bodies). */
MAST_API mast_status mast_pair_count(const mast_sim* sim, int32_t* count);
/* Pair k (0 .. count-1). */
MAST_API mast_status mast_pair(const mast_sim* sim, int32_t k, struct mast_pair* out);

/* --- joint loads -------------------------------------------------------------------------- */

/* A sample of the loads a payload's fixed joint applies, taken every ODE step while the
 * payload is in ODE (zero once the joint is destroyed). */
struct mast_joint_load {
  double t_s;
  int32_t body;
  /* 1 while the fixed joint exists. */
  int32_t joint_active;
  /* Force on the payload, payload body axes, N. */
  double force_body_n[3];
  /* Torque on the payload about its interface point, payload body axes, N m. */
  double torque_interface_body_nm[3];
};

/* Number of joint load samples so far. */
MAST_API mast_status mast_joint_load_count(const mast_sim* sim, int32_t* count);
/* Joint load sample k (0 .. count-1). */
MAST_API mast_status mast_joint_load(const mast_sim* sim, int32_t k, struct mast_joint_load* out);

/* --- host commands ------------------------------------------------------------------------ */

/* Separates an attached payload now instead of at its scheduled time: its joint is released
 * and its actuators push at once. MAST_NOT_ATTACHED if the body is the upper stage or already
 * released. */
MAST_API mast_status mast_separate_now(mast_sim* sim, int32_t body);
/* Applies a host load to a body over the next step only (the first step taken by the next
 * mast_step or mast_advance_to), then it is cleared; several calls before a step add up.
 * In host-driven mode the upper stage takes none (MAST_WRONG_MODE), and a load on a payload
 * riding on it has no effect.
 * The force acts through the body's CoG; an attached body (riding in the upper composite)
 * passes it to the composite at the body's CoG, so it also adds a torque about the
 * composite's CoG.
 * @param force_eci_n Force, ECI axes, N; finite. NULL means zero.
 * @param torque_body_nm Torque, the body's axes, N m; finite. NULL means zero. */
MAST_API mast_status mast_apply_host_force(mast_sim* sim, int32_t body, const double force_eci_n[3],
                                           const double torque_body_nm[3]);

/* --- host-driven mode (0.2.0) --------------------------------------------------------------
 *
 * In a sim created with MAST_CREATE_HOST_DRIVEN the host flies the upper stage: it gives the
 * upper stage's state from its own flight-dynamics propagation, and MAST computes the payloads
 * relative to it. The upper stage is kinematic: the reactions of the separation springs and
 * joints, drag, host forces and the scenario's AOCS timeline (not run) do not move it. Attached
 * payloads ride with it; released payloads are pushed by their springs against it (the springs
 * push only the payload: the stage's recoil is whatever the host's trajectory says); free
 * payloads propagate under the scenario's gravity and drag. The scenario's initial state places
 * everything at t = 0 (a state prescribed at t = 0 moves the upper stage and what rides on it,
 * not the payloads free from the start).
 *
 * A host loop:
 *   for each host step to t_k: propagate the stage to t_k;
 *       mast_set_upper_stage_state(sim, t_k, &state_k); mast_advance_to(sim, t_k);
 *
 * Between two prescribed times MAST may take several steps of its own (1 ms steps during a
 * separation); the stage then follows a cubic Hermite in position through both velocities and,
 * in attitude, q0 exp(theta) with theta a cubic Hermite of the rotation vector through both
 * rates (exact for a constant spin about a fixed axis), and lands exactly on the prescribed
 * state. Stepping stops at the last prescribed time: mast_step stops there (MAST_OK), and
 * mast_advance_to beyond it is MAST_OUT_OF_RANGE. A fly-by between the stage and a payload is
 * not refined within a step (the step's end value stands). */

/* Prescribes the upper stage's state at t_s: the state of its own CoG as mast_body_state(sim,
 * 0, ...) reports it (ECI position and velocity, quaternion body -> ECI (w, x, y, z) of norm 1
 * within 1e-6 (it is normalised), body rates). t_s == the current time moves it now.
 * @param t_s finite and >= the current time.
 * @return MAST_OK; MAST_WRONG_MODE outside host-driven mode; MAST_INVALID_ARGUMENT for NULL,
 *         a non-finite number or a quaternion that is not a unit one; MAST_OUT_OF_RANGE for
 *         t_s before the current time; MAST_FAILED_STATE after a numerical failure. */
MAST_API mast_status mast_set_upper_stage_state(mast_sim* sim, double t_s,
                                                const struct mast_body_state* state);
/* *on = 1 in host-driven mode, else 0; *until_s (may be NULL) = the last prescribed time. */
MAST_API mast_status mast_host_driven(const mast_sim* sim, int32_t* on, double* until_s);

/* --- batch Monte Carlo (0.2.0) -------------------------------------------------------------
 *
 * A campaign as `mast mc SCENARIO --runs N --seed S --threads T --out DIR` runs it, with the
 * same code: DIR/campaign.json, DIR/runs.csv (one row per run, in run order, byte-identical to
 * `mast mc`'s for the same scenario and seed), DIR/mc_summary.json (docs/monte_carlo.md). */

/* Progress callback: called on the calling thread after each row written, with the rows in
 * runs.csv, the total and the collisions so far. Return 0 to go on, non-zero to stop: the
 * campaign stops at once (worker processes are ended; worker threads finish the run they are
 * in), mast_mc_run_* returns MAST_CANCELLED,
 * and DIR holds campaign.json and runs.csv with the header and the complete rows of runs
 * 0 .. done-1 (nothing of the runs in flight), and no mc_summary.json: resume it with
 * resume = 1 (or `mast mc ... --resume`). */
typedef int32_t (*mast_mc_progress_fn)(void* user, int64_t runs_done, int64_t runs_total,
                                       int64_t collisions);

/* Options of a batch run; caller-allocated, zeroed, struct_size set (as mast_create_options). */
struct mast_mc_options {
  /* sizeof(struct mast_mc_options); at least the 0.2.0 size (56 bytes on LP64). */
  uint32_t struct_size;
  /* Workers: processes (POSIX fork), or threads with MAST_MC_THREADS; 0: one per core.
   * Results do not depend on it. */
  int32_t workers;
  /* Runs 0 .. runs-1, runs >= 1. */
  int64_t runs;
  /* The campaign seed. */
  uint64_t seed;
  /* The output directory (created with its parents if missing). */
  const char* out_dir;
  /* May be NULL. */
  mast_mc_progress_fn progress;
  void* user;
  /* 1: continue the campaign in out_dir (keep its complete rows, run the missing ones). */
  int32_t resume;
  int32_t reserved;
  /* --- 0.3.0 (a struct_size of 56, the 0.2.0 size, leaves these zero) --- */
  /* MAST_MC_* bits. */
  uint32_t flags;
  uint32_t reserved_0_3;
};
/* Run the workers as threads of the calling process (each with its own simulation and ODE
 * world) instead of forked processes: for a host that must not fork (a multi-threaded host,
 * an interpreter). runs.csv is byte-identical to the processes' (and `mast mc`'s). A cancel
 * from the callback then waits for the runs in progress (at most one per thread; their rows
 * are not written). (0.3.0) */
#define MAST_MC_THREADS 1u

/* Counts of a batch run (may be NULL). */
struct mast_mc_result {
  /* Rows in runs.csv, runs of the range, and of them collisions and numerical failures. */
  int64_t runs_done;
  int64_t runs_total;
  int64_t collisions;
  int64_t failures;
};

/* out_dir is locked while the call runs (out_dir/mast.lock, as `mast mc` does): a directory
 * that another process (or another call) is writing is refused with MAST_IO_ERROR, the
 * message naming the holder's PID. The worker processes die with the calling process.
 *
 * Runs a campaign of a scenario file (recorded in campaign.json, so `mast replay` works).
 * @return MAST_OK, MAST_INVALID_ARGUMENT, MAST_INVALID_SCENARIO (diagnostics in errbuf),
 *         MAST_CANCELLED, MAST_IO_ERROR (out_dir not writable, --resume of another campaign),
 *         MAST_ERROR. errbuf as in mast_create_from_json. */
MAST_API mast_status mast_mc_run_file(const char* path, const struct mast_mc_options* options,
                                      struct mast_mc_result* result, char* errbuf,
                                      size_t errbuf_size);
/* The same for JSON text (campaign.json then names no scenario file: `mast replay` cannot
 * re-run it; the ABI can, with mast_create_from_json_ex). */
MAST_API mast_status mast_mc_run_json(const char* json_text, const struct mast_mc_options* options,
                                      struct mast_mc_result* result, char* errbuf,
                                      size_t errbuf_size);

#if defined(__cplusplus) && defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
#ifdef __cplusplus
}
#endif

#endif /* MAST_MAST_H */
