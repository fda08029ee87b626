/*
 * mast.h -- the C ABI of MAST, the satellite-separation simulation engine.
 *
 * A host (a flight dynamics tool, a script through ctypes) embeds the engine through this
 * header only: C99, fixed-width integers and doubles, no C++, ODE, Eigen or JSON types.
 *
 * Conventions (in the manner of SQLite and MuJoCo):
 * - A simulation is an opaque handle, mast_sim, made by mast_create_from_json or
 *   mast_create_from_file and released by mast_destroy (mast_destroy(NULL) is a no-op).
 * - Every function returns a mast_status except these: mast_version_number,
 *   mast_version_string, mast_status_name, mast_errmsg, mast_errbuf_needed (they return
 *   their value) and mast_destroy (void). The values of mast_status are fixed forever; new
 *   codes are appended and a value is never reused. Each function lists the codes it returns;
 *   MAST_ERROR (an internal error: out of memory, an engine exception) may come from any
 *   function that returns a status.
 * - Calls on a NULL handle return MAST_INVALID_ARGUMENT (and write no message: mast_errmsg(NULL)
 *   is a static "sim is NULL").
 * - Error messages are kept per handle and per thread: mast_errmsg(sim) returns the message
 *   of the calling thread's last call on sim, "" when that call succeeded (or there was none).
 *   The pointer stays valid, and its text unchanged, until the calling thread's next call on
 *   sim, or mast_destroy(sim). So a failed call and its mast_errmsg belong on one thread.
 *   (0.3.0; before, the message lived in the handle and every call wrote it.)
 * - A function taking `const mast_sim*` (a query) never changes the handle: any number of
 *   threads may call queries on one handle at once, as long as no thread calls a function
 *   taking `mast_sim*` on it at the same time. (0.3.0)
 * - Create and batch calls have no handle: they write their messages into the caller's errbuf
 *   (errbuf_size bytes, NUL-terminated, truncated to errbuf_size - 1 characters; "" on
 *   success). errbuf NULL is allowed (errbuf_size is then ignored); a non-NULL errbuf with
 *   errbuf_size 0 is MAST_INVALID_ARGUMENT (nothing else is done). mast_errbuf_needed() then
 *   says how many bytes the whole text needed.
 * - Output structs are allocated by the caller. A struct never changes once released: new
 *   fields come in a new struct and a new function with a _v2 suffix. They have no typedef:
 *   each is named as the function that fills it (as struct stat and stat()), so declare
 *   `struct mast_body_state s; mast_body_state(sim, 0, &s);`. (Option structs, which the
 *   caller fills, carry a struct_size and grow at their end.)
 * - Units and frames are in the names: _m, _mps, _s, _n (N), _nm (N m), _radps; _eci is the
 *   Earth-centred inertial frame, _body the body's own axes, _lvlh the local vertical local
 *   horizontal frame of the upper stage (x along-track, y negative orbit normal, z to the
 *   Earth's centre).
 * - Bodies are numbered 0 .. count-1: 0 is the upper stage (with its dispensers), then the
 *   payloads in scenario order.
 * - After a numerical failure (a NaN or a runaway state found while stepping) the call that
 *   found it returns MAST_NUMERICAL_FAILURE and the sim stays failed (mast_failed says so):
 *   calls that advance or command it (mast_step, mast_advance_to, mast_separate_now,
 *   mast_apply_host_force, mast_apply_host_load_eci, mast_set_upper_stage_state) return
 *   MAST_FAILED_STATE until mast_reset. Queries still answer, with the state at the failure.
 * - Results do not depend on how a run is cut into calls: mast_advance_to(t) once, in host
 *   steps of any size (0.1 s, 0.37 s, ...), or a mast_step loop reach the same states at a
 *   common time, bit for bit. The run takes its own steps; a time between two of them is
 *   looked ahead to (see mast_advance_to), and the AOCS is a discrete
 *   controller on its own clock (/aocs/controller/rate_hz, scenarios/SCHEMA.md). Host commands
 *   (mast_separate_now, host loads) and host-driven mode do change the run where they act.
 *   (0.3.0; before, a host stepping every 0.1 s moved vega_ssms's upper stage by 21 m.)
 * - No C++ exception crosses this interface.
 *
 * Thread safety: a handle is used by one thread at a time for calls taking `mast_sim*`;
 * queries (`const mast_sim*`) may run on several threads at once (see above). Different
 * handles on different threads at once are safe: they share no mutable state (each sim's ODE
 * world steps with its own threading implementation). The functions without a handle may be
 * called from any thread at any time.
 *
 * Windows: the library is built with MAST_BUILDING_LIBRARY defined (dllexport); a consumer
 * gets dllimport, or nothing with MAST_STATIC defined (linking the static library).
 */
#ifndef MAST_MAST_H
#define MAST_MAST_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32) && defined(MAST_STATIC)
#define MAST_API
#elif defined(_WIN32) && defined(MAST_BUILDING_LIBRARY)
#define MAST_API __declspec(dllexport)
#elif defined(_WIN32)
#define MAST_API __declspec(dllimport)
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
 * flags to mast_mc_options (MAST_MC_THREADS: worker threads), then (issue 20): messages per
 * handle and thread, queries that never change the handle, MAST_HOST_STATE_NEEDED (12),
 * mast_errbuf_needed, mast_failed, mast_body_states (all states in one call),
 * mast_apply_host_load_eci, mast_body_mass, mast_environment, host-driven reactions
 * (mast_host_reaction), base_dir in both option structs and force in mast_mc_options, and
 * Windows dllimport for consumers. A minor version only adds; a function, struct or enum value of an older minor version never changes. */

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
  /* A file or directory could not be written or read (batch Monte Carlo output), or a
   * campaign directory already holds outputs (resume and force both 0). (0.2.0) */
  MAST_IO_ERROR = 11,
  /* Host-driven mode: the upper stage's motion is prescribed only up to the current time, so
   * no step can be taken; call mast_set_upper_stage_state first. (0.3.0) */
  MAST_HOST_STATE_NEEDED = 12
} mast_status;

/* The name of a status code ("MAST_OK", ...); a static string, "MAST_UNKNOWN" for others. */
MAST_API const char* mast_status_name(mast_status status);

/* The size in bytes, with the terminating NUL, that the whole message of the calling thread's
 * last call taking an errbuf (mast_create_*, mast_mc_run_*) needed: larger than the
 * errbuf_size given means the text in errbuf was truncated; call again with a buffer this
 * large to read it whole. 1 after a call with an empty message, 0 before any such call on
 * this thread. Per thread, so any thread may call it. (0.3.0) */
MAST_API size_t mast_errbuf_needed(void);

/* --- lifecycle ---------------------------------------------------------------------------- */

/* The opaque simulation handle. */
typedef struct mast_sim mast_sim;

/* Loads a scenario from JSON text (schema v1, scenarios/SCHEMA.md) and assembles it at
 * t = 0. Files the scenario names (the AOCS file) are resolved from the working directory
 * (mast_create_from_json_ex: from options->base_dir); a file that cannot be read is
 * MAST_INVALID_SCENARIO with a message naming the absolute path it looked at.
 * @param json_text NUL-terminated JSON text.
 * @param out Receives the new handle on success, NULL on failure (when out is not NULL).
 * @param errbuf On failure, receives every diagnostic, one "json/path: message" per line,
 *        NUL-terminated and truncated to errbuf_size - 1 characters (mast_errbuf_needed()
 *        gives the size the whole text needs). May be NULL (then errbuf_size is ignored).
 *        Set to "" on success.
 * @param errbuf_size Size of errbuf in bytes; >= 1 when errbuf is not NULL.
 * @return MAST_OK; MAST_INVALID_ARGUMENT (json_text or out NULL, errbuf non-NULL with
 *         errbuf_size 0); MAST_INVALID_SCENARIO; MAST_NUMERICAL_FAILURE (the initial state is
 *         not finite); MAST_ERROR. */
MAST_API mast_status mast_create_from_json(const char* json_text, mast_sim** out, char* errbuf,
                                           size_t errbuf_size);
/* Loads a scenario file (files it names are resolved from its folder); as
 * mast_create_from_json otherwise (MAST_INVALID_ARGUMENT for a NULL path). */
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
  /* --- 0.3.0 (a struct_size of 24, the 0.2.0 size, leaves these zero) --- */
  /* mast_create_from_json_ex: the folder that relative file names in the JSON text (the AOCS
   * file) are resolved from; NULL or "" = the working directory. mast_create_from_file_ex:
   * NULL or "" = the scenario file's folder (the default), else this folder. */
  const char* base_dir;
};
/* Apply the scenario's dispersions, drawn for (seed, run) as by `mast mc`. */
#define MAST_CREATE_DISPERSED 1u
/* Host-driven mode: the host prescribes the upper stage's state (mast_set_upper_stage_state)
 * and MAST computes the payloads relative to it. */
#define MAST_CREATE_HOST_DRIVEN 2u

/* mast_create_from_json with options (NULL options = mast_create_from_json). A draw that keeps
 * breaking its rules is MAST_INVALID_SCENARIO with the message.
 * @return as mast_create_from_json; MAST_INVALID_ARGUMENT also for a struct_size below 24,
 *         unknown flag bits, run < 0 with MAST_CREATE_DISPERSED, or non-zero bytes beyond the
 *         struct this library knows. */
MAST_API mast_status mast_create_from_json_ex(const char* json_text,
                                              const struct mast_create_options* options,
                                              mast_sim** out, char* errbuf, size_t errbuf_size);
/* mast_create_from_file with options. */
MAST_API mast_status mast_create_from_file_ex(const char* path,
                                              const struct mast_create_options* options,
                                              mast_sim** out, char* errbuf, size_t errbuf_size);
/* The number of dispersed values of the sim's draw (0 without MAST_CREATE_DISPERSED).
 * @return MAST_OK; MAST_INVALID_ARGUMENT (sim or count NULL). */
MAST_API mast_status mast_dispersion_count(const mast_sim* sim, int32_t* count);
/* Dispersed value k (0 .. count-1) in draw order: its name as in the runs.csv header
 * ("sat_a.mass_kg", "upper_stage.attitude_deg.x", ...; valid until the sim is destroyed) and
 * the value drawn, in the unit of its name. Either output may be NULL.
 * @return MAST_OK; MAST_INVALID_ARGUMENT (sim NULL); MAST_OUT_OF_RANGE (k outside). */
MAST_API mast_status mast_dispersion(const mast_sim* sim, int32_t k, const char** name,
                                     double* value);
/* The run's own seed (runs.csv column `seed`), 0 without MAST_CREATE_DISPERSED.
 * @return MAST_OK; MAST_INVALID_ARGUMENT (sim or seed NULL). */
MAST_API mast_status mast_run_seed(const mast_sim* sim, uint64_t* seed);

/* Releases a handle and everything it owns. NULL is a harmless no-op. */
MAST_API void mast_destroy(mast_sim* sim);
/* The message of the calling thread's last call on this handle: "" when it succeeded (or
 * when this thread made none). Valid, and unchanged, until this thread's next call on the
 * handle or mast_destroy. For sim == NULL a static "sim is NULL". Never writes the handle. */
MAST_API const char* mast_errmsg(const mast_sim* sim);

/* --- stepping ----------------------------------------------------------------------------- */

/* Back to t = 0, as just created; clears a failed state, the events, the event cursor and any
 * pending host load (a host-driven sim stays host-driven, with nothing prescribed).
 * @return MAST_OK; MAST_INVALID_ARGUMENT (sim NULL); MAST_NUMERICAL_FAILURE (the initial
 *         state is not finite: the sim is failed). */
MAST_API mast_status mast_reset(mast_sim* sim);
/* Takes n steps of the scenario's multi-rate policy (coast steps, separation steps, exact
 * stops on events, outputs and AOCS ticks). Stops early, with MAST_OK, at the end time or when
 * a collision stops the run (see mast_finished); n steps of a finished sim are MAST_OK and do
 * nothing. Host-driven mode: stops at the last prescribed time; if it could take no step at
 * all because nothing is prescribed beyond the current time (and the run is not finished) it
 * returns MAST_HOST_STATE_NEEDED, so `while (!finished) mast_step(sim, 1)` cannot spin.
 * @param n Number of steps, >= 0. Usually 1 for a host driving the loop.
 * @return MAST_OK; MAST_INVALID_ARGUMENT (sim NULL, n < 0); MAST_NUMERICAL_FAILURE;
 *         MAST_FAILED_STATE; MAST_HOST_STATE_NEEDED. */
MAST_API mast_status mast_step(mast_sim* sim, int32_t n);
/* Advances until t_s, landing exactly on it (t_s is clamped to the scenario's end time); stops
 * early if a collision stops the run. t_s equal to the current time does nothing (MAST_OK).
 * The run takes its own steps (those of one call to the end time) up to the last one ending
 * at or before t_s; when t_s falls between two of them the state at t_s is looked ahead to
 * without changing the run: mast_time and the body queries (mast_body_state,
 * mast_body_states, mast_body_state_lvlh) then give t_s and the bodies' states there.
 * - In a coast (no body hosted in ODE) the bodies are integrated to t_s on a copy; the
 *   records (events, separations, pairs, joint loads) are those of the run's last step (at
 *   most one step, <= coast_dt_s, behind: an event in between appears when a later call takes
 *   that step). mast_separate_now and host loads at such a time first take the step to t_s
 *   for real (the run then depends on where they act, as it must).
 * - While bodies are in ODE (springs pushing, a CubeSat on its rail, a window with
 *   window_joint "ode") the run's own step across t_s is taken and the
 *   states at t_s interpolated within it (cubic Hermite in position and velocity, slerp in
 *   attitude, linear in rate); the records then include that step (at most 1.5
 *   separation_dt_s ahead), and mast_separate_now and host loads act at its end.
 * In host-driven mode the steps end at t_s itself.
 * @param t_s Target time, s since the scenario start; finite and >= the current time.
 * @return MAST_OK; MAST_INVALID_ARGUMENT (sim NULL, t_s not finite); MAST_OUT_OF_RANGE (t_s
 *         before the current time; host-driven mode: beyond the last prescribed time);
 *         MAST_NUMERICAL_FAILURE; MAST_FAILED_STATE. */
MAST_API mast_status mast_advance_to(mast_sim* sim, double t_s);
/* The simulation time, s since the scenario start.
 * The queries below return MAST_OK, or MAST_INVALID_ARGUMENT when sim or an output pointer is
 * NULL, unless they list more. */
MAST_API mast_status mast_time(const mast_sim* sim, double* t_s);
/* The scenario's end time, s. */
MAST_API mast_status mast_end_time(const mast_sim* sim, double* t_end_s);
/* *finished = 1 at the end time or after a collision stopped the run, else 0. */
MAST_API mast_status mast_finished(const mast_sim* sim, int32_t* finished);
/* *stopped = 1 when a geometric collision stopped the run, else 0. */
MAST_API mast_status mast_stopped_by_collision(const mast_sim* sim, int32_t* stopped);
/* *failed = 1 after a numerical failure (calls that advance the sim then return
 * MAST_FAILED_STATE) until mast_reset, else 0. A loop reads
 * `while (!finished && !failed) mast_step(sim, 1)`. (0.3.0) */
MAST_API mast_status mast_failed(const mast_sim* sim, int32_t* failed);

/* --- bodies ------------------------------------------------------------------------------- */

/* Number of bodies (the upper stage and the payloads). */
MAST_API mast_status mast_body_count(const mast_sim* sim, int32_t* count);
/* The index of the body with this name (exact match), or MAST_NOT_FOUND (*index = -1). */
MAST_API mast_status mast_body_index(const mast_sim* sim, const char* name, int32_t* index);
/* The name of body index; *name is valid until the sim is destroyed.
 * @return MAST_OK; MAST_INVALID_ARGUMENT; MAST_OUT_OF_RANGE (index outside 0 .. count-1). */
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

/* The state of body index now (also while attached: then it moves with the composite).
 * @return MAST_OK; MAST_INVALID_ARGUMENT; MAST_OUT_OF_RANGE. */
MAST_API mast_status mast_body_state(const mast_sim* sim, int32_t index, struct mast_body_state* out);

/* The columns of a row of mast_body_states: the fields of struct mast_body_state in order. */
#define MAST_STATE_POS_ECI_M 0         /* 0, 1, 2: CoG position, ECI, m */
#define MAST_STATE_VEL_ECI_MPS 3       /* 3, 4, 5: CoG velocity, ECI, m/s */
#define MAST_STATE_QUAT_BODY_TO_ECI_WXYZ 6 /* 6 .. 9: quaternion body -> ECI, w x y z */
#define MAST_STATE_RATE_BODY_RADPS 10  /* 10, 11, 12: rate wrt ECI, body axes, rad/s */
#define MAST_STATE_COLUMNS 13
/* The states of bodies 0 .. n-1 in one call, into a caller-allocated array of n rows of
 * MAST_STATE_COLUMNS doubles (row-major: states[13 * i + c] is column c of body i), each row
 * exactly what mast_body_state(sim, i, ...) gives. n = mast_body_count for all. (0.3.0)
 * @param n 0 .. the body count.
 * @param states n * MAST_STATE_COLUMNS doubles (may be NULL when n = 0).
 * @return MAST_OK; MAST_INVALID_ARGUMENT (sim NULL, states NULL with n > 0);
 *         MAST_OUT_OF_RANGE (n < 0 or n > the body count). */
MAST_API mast_status mast_body_states(const mast_sim* sim, int32_t n, double* states);

/* The state of a body's CoG relative to the upper stage's CoG, in the upper stage's LVLH
 * frame (defined by the upper stage's CoG position and velocity). */
struct mast_body_state_lvlh {
  /* Position of the body's CoG minus the upper stage's, LVLH axes, m. */
  double pos_lvlh_m[3];
  /* Velocity as seen in the rotating LVLH frame (d/dt in LVLH of pos_lvlh_m), LVLH axes,
   * m/s: C^T (v_rel - w_lvlh x r_rel) with C the LVLH -> ECI matrix. */
  double vel_lvlh_mps[3];
};

/* The state of body index relative to the upper stage in its LVLH frame (zero for index 0).
 * @return MAST_OK; MAST_INVALID_ARGUMENT; MAST_OUT_OF_RANGE. */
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
  /* Free text with numbers and units; valid until the next mast_reset or mast_destroy on the
   * handle (0.3.0: it no longer moves when the sim steps). */
  const char* detail;
};

/* Number of events so far. Events are appended in time order; mast_reset clears them. */
MAST_API mast_status mast_event_count(const mast_sim* sim, int32_t* count);
/* Event k (0 .. count-1). MAST_OUT_OF_RANGE for k outside. */
MAST_API mast_status mast_event(const mast_sim* sim, int32_t k, struct mast_event* out);
/* Events since the last call: the next event not yet returned by this function (a cursor per
 * handle, back to the first event on mast_reset). *got = 1 with *out set, or 0 when there is
 * none yet. Moves the handle's cursor: it takes `mast_sim*` (not a query). */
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
/* Separation k (0 .. count-1), in the order they completed. MAST_OUT_OF_RANGE for k outside. */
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
/* Pair k (0 .. count-1). MAST_OUT_OF_RANGE for k outside. */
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
/* Joint load sample k (0 .. count-1). MAST_OUT_OF_RANGE for k outside. */
MAST_API mast_status mast_joint_load(const mast_sim* sim, int32_t k, struct mast_joint_load* out);

/* --- host commands ------------------------------------------------------------------------ */

/* Separates an attached payload now instead of at its scheduled time: its joint is released
 * and its actuators push at once.
 * @return MAST_OK; MAST_INVALID_ARGUMENT (sim NULL); MAST_OUT_OF_RANGE (body outside);
 *         MAST_NOT_ATTACHED (the upper stage, or a payload already released);
 *         MAST_FAILED_STATE; MAST_NUMERICAL_FAILURE. */
MAST_API mast_status mast_separate_now(mast_sim* sim, int32_t body);
/* Applies a host load to a body over the next step only (the first step taken by the next
 * mast_step or mast_advance_to), then it is cleared; several calls before a step add up.
 * In host-driven mode the upper stage takes none (MAST_WRONG_MODE), and a load on a payload
 * riding on it has no effect.
 * The force acts through the body's CoG; an attached body (riding in the upper composite)
 * passes it to the composite at the body's CoG, so it also adds a torque about the
 * composite's CoG.
 * (mast_apply_host_load_eci takes the torque in ECI axes: the same load, other axes.)
 * @param force_eci_n Force, ECI axes, N; finite. NULL means zero.
 * @param torque_body_nm Torque about the body's CoG, the body's axes, N m; finite. NULL
 *        means zero.
 * @return MAST_OK; MAST_INVALID_ARGUMENT (sim NULL, a component not finite);
 *         MAST_OUT_OF_RANGE (body outside); MAST_WRONG_MODE (the upper stage in host-driven
 *         mode); MAST_FAILED_STATE. */
MAST_API mast_status mast_apply_host_force(mast_sim* sim, int32_t body, const double force_eci_n[3],
                                           const double torque_body_nm[3]);
/* mast_apply_host_force with both vectors in ECI axes: a force through the body's CoG and a
 * torque about its CoG (the body's axes at the step start are used to hold it in the body
 * frame over the step, as mast_apply_host_force does). Same rules and codes. (0.3.0) */
MAST_API mast_status mast_apply_host_load_eci(mast_sim* sim, int32_t body,
                                              const double force_eci_n[3],
                                              const double torque_eci_nm[3]);

/* --- host-driven mode (0.2.0) --------------------------------------------------------------
 *
 * In a sim created with MAST_CREATE_HOST_DRIVEN the host flies the upper stage: it gives the
 * upper stage's state from its own flight-dynamics propagation, and MAST computes the payloads
 * relative to it. The upper stage is kinematic: the reactions of the separation springs and
 * joints, drag, host forces and the scenario's AOCS do not move it. Attached payloads ride
 * with it; released payloads are pushed by their springs against it (the springs push only
 * the payload: the stage's recoil is whatever the host's trajectory says); free payloads
 * propagate under the scenario's gravity and drag. For the recoil, MAST reports what its
 * own model would apply to the stage, for the host to apply to its model of it (0.3.0):
 * mast_host_reaction (the joints' and springs' reaction, the drag), mast_aocs_command (the
 * scenario's AOCS runs on the prescribed state: its torque and thrust), mast_body_mass (which
 * bodies ride in the upper composite, with their mass properties) and mast_environment (the
 * gravity model and constants). A host stepping at 1 ms while payloads are jointed or
 * released and at 1 s otherwise, applying each reported impulse at the end of its step,
 * gets vega_ssms's separation velocities of the free-running sim within 1 mm/s
 * (test/c_api/host_recoil_test.c). The scenario's initial state places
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
 *         t_s before the current time; MAST_FAILED_STATE after a numerical failure;
 *         MAST_NUMERICAL_FAILURE (a jump at the current time to a runaway state). */
MAST_API mast_status mast_set_upper_stage_state(mast_sim* sim, double t_s,
                                                const struct mast_body_state* state);
/* *on = 1 in host-driven mode, else 0; *until_s (may be NULL) = the last prescribed time. */
MAST_API mast_status mast_host_driven(const mast_sim* sim, int32_t* on, double* until_s);

/* What the released payloads' separation springs and dispenser rails (the recoil) and the drag
 * put on the upper stage over the steps taken since the last mast_set_upper_stage_state (from
 * t0_s to t1_s, the current time), in host-driven mode (all zero otherwise). ECI axes; the
 * angular impulse and torque are about the upper stage's own CoG (mast_body_state(sim, 0,
 * ...)'s position at the start of each step). (0.3.0)
 * A payload on its fixed joint (MAST_PHASE_JOINTED) is held rigidly to the stage until its
 * release: the host counts it in its rigid model of the upper composite, as those in
 * MAST_PHASE_COMPOSITE, and its joint's load is internal to that composite (not reported; fed
 * back a step late it would make the host's stage unstable). At the release it leaves the
 * composite (the composite is rigid: the stage's own motion does not jump). */
struct mast_host_reaction {
  double t0_s;
  double t1_s;
  /* The springs' and rails' force on the upper stage, integrated over [t0_s, t1_s], N s. */
  double impulse_eci_ns[3];
  /* Their torque about the upper stage's CoG, integrated, N m s. */
  double angular_impulse_eci_nms[3];
  /* The drag on the upper composite (at its CoG), integrated, N s (0 with drag off). */
  double drag_impulse_eci_ns[3];
  /* The last step's mean force and torque of the springs and rails, N, N m, and its length,
   * s (0 before any step since t0_s). */
  double last_force_eci_n[3];
  double last_torque_eci_nm[3];
  double last_dt_s;
};
/* @return MAST_OK; MAST_INVALID_ARGUMENT (sim or out NULL). */
MAST_API mast_status mast_host_reaction(const mast_sim* sim, struct mast_host_reaction* out);

/* The AOCS's command in force now (0.3.0): the control torque held since its last tick (the
 * controller runs on its own clock, /aocs/controller/rate_hz), and the thrust of the burn in
 * progress, which act on the upper composite (in host-driven mode: what the host applies to
 * its stage; the AOCS senses the prescribed state). Zero without an AOCS. */
struct mast_aocs_command {
  /* Torque, upper stage body axes, N m (a couple: the same about any point). */
  double torque_body_nm[3];
  /* Thrust through the upper composite's CoG as it acts from now (a boost along the engine
   * axis turns with the stage), ECI, N. */
  double thrust_eci_n[3];
  /* The next tick (where the torque may change), s, or -1 when none is due (no AOCS, or the
   * coast mode with a zero torque); the end of the burn in progress, s, or -1. */
  double t_next_tick_s;
  double t_burn_end_s;
};
/* @return MAST_OK; MAST_INVALID_ARGUMENT (sim or out NULL). */
MAST_API mast_status mast_aocs_command(const mast_sim* sim, struct mast_aocs_command* out);

/* Where a body is in its separation (mast_body_mass.phase; values fixed forever). */
#define MAST_PHASE_COMPOSITE 0 /* rides rigidly in the upper composite (the upper stage too) */
#define MAST_PHASE_JOINTED 1   /* on its fixed joint in its pre-separation window, before release
                                * (rigid, in the upper composite; with window_joint "ode" and in
                                * host-driven mode its own ODE body) */
#define MAST_PHASE_RELEASED 2  /* released: springs pushing, or on its dispenser rail */
#define MAST_PHASE_FREE 3      /* free flight (also a body free from the start) */

/* A body's own mass properties (the upper stage's include its dispensers) and phase. */
struct mast_body_mass {
  double mass_kg;
  /* The CoG from the body frame's origin, body axes, m. */
  double cog_body_m[3];
  /* Inertia about the CoG, body axes, kg m^2, row-major (element [3 * i + j]); off-diagonal
   * elements are -integral(x_i x_j dm). */
  double inertia_cog_body_kgm2[9];
  /* MAST_PHASE_*. A host-driven host's rigid model of the upper composite is the upper stage
   * and the bodies in MAST_PHASE_COMPOSITE or MAST_PHASE_JOINTED (see mast_host_reaction),
   * whose mass properties follow from theirs and their states (mast_body_state: CoG positions
   * and attitudes). */
  int32_t phase;
  int32_t reserved;
};
/* @return MAST_OK; MAST_INVALID_ARGUMENT; MAST_OUT_OF_RANGE (index outside). (0.3.0) */
MAST_API mast_status mast_body_mass(const mast_sim* sim, int32_t index, struct mast_body_mass* out);

/* Gravity models (mast_environment.gravity_model; values fixed forever). */
#define MAST_GRAVITY_NONE 0
#define MAST_GRAVITY_POINT_MASS 1
#define MAST_GRAVITY_J2 2 /* point mass + J2 */
#define MAST_GRAVITY_J3 3 /* point mass + J2 + J3 (paper eqs. 4-6; the z row of J3 is the
                           * gradient of its potential) */

/* The environment the sim uses (the scenario's /simulation/environment), so that a host's own
 * propagation uses the same field: a = -mu r / |r|^3 plus the zonal terms of the model, ECI.
 * (0.3.0) */
struct mast_environment {
  double mu_m3ps2;
  double earth_radius_m;
  double j2;
  double j3;
  /* The Earth's rotation rate about ECI z (the atmosphere co-rotates), rad/s. */
  double earth_rate_radps;
  /* MAST_GRAVITY_*. */
  int32_t gravity_model;
  /* 1 when drag acts (mast_host_reaction reports it on the upper composite). */
  int32_t drag;
};
/* @return MAST_OK; MAST_INVALID_ARGUMENT (sim or out NULL). */
MAST_API mast_status mast_environment(const mast_sim* sim, struct mast_environment* out);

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
  /* 1: continue the campaign in out_dir (keep its complete rows, run the missing ones). With
   * resume = 0 an out_dir that holds outputs of a campaign (campaign.json, runs.csv,
   * mc_summary.json or their temporaries) is refused with MAST_IO_ERROR, as `mast mc` refuses
   * it, unless force = 1. */
  int32_t resume;
  int32_t reserved;
  /* --- 0.3.0 (a struct_size of 56, the 0.2.0 size, leaves these zero) --- */
  /* MAST_MC_* bits. */
  uint32_t flags;
  /* 1: replace the outputs of a previous campaign in out_dir (only those files are removed),
   * as `mast mc --force`; 0 or 1, and not with resume = 1. */
  int32_t force;
  /* mast_mc_run_json: the folder relative file names in the JSON text (the AOCS file) are
   * resolved from; NULL or "" = the working directory. mast_mc_run_file: NULL or "" = the
   * scenario file's folder, else this folder. */
  const char* base_dir;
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
 * @return MAST_OK; MAST_INVALID_ARGUMENT (path or options NULL, struct_size below 56, runs < 1,
 *         workers < 0, no out_dir, resume or force not 0/1, both 1, unknown flags, errbuf
 *         non-NULL with errbuf_size 0); MAST_INVALID_SCENARIO (diagnostics in errbuf);
 *         MAST_CANCELLED; MAST_IO_ERROR (out_dir not writable or locked, outputs of a previous
 *         campaign without resume or force, resume of another campaign); MAST_ERROR. errbuf
 *         as in mast_create_from_json. */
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
