"""MAST from Python: a ctypes wrapper over the C ABI (bindings_c/include/mast/mast.h, 0.3.0).

    import mast
    with mast.Sim.from_file("scenarios/separation_demo.json", numpy=True) as sim:
        while not sim.finished:
            sim.advance_to(sim.time + 1.0)
            states = sim.body_states()      # (n, 13): pos_eci_m, vel_eci_mps, quat wxyz, rate
        print(sim.body_state("mini_sat")["pos_eci_m"])   # bodies by index or by name

    # one Monte Carlo draw (run 7 of `mast mc S --seed 42`), and its dispersed values
    with mast.Sim.from_file("s.json", seed=42, run=7) as sim:
        print(sim.dispersions())
    # a batch campaign with a progress callback (return True to stop it)
    mast.mc_run("s.json", runs=100, seed=42, out_dir="out/mc",
                progress=lambda done, total, collisions: print(done, total))

Install from the checkout with `pip install -e bindings_c/python` (or without -e, then point
$MAST_LIBRARY at libmast.so). The library is found from $MAST_LIBRARY, else libmast.so next to
this file, in ../../build (the checkout's build), in ./build, or on the loader's path.

numpy is optional: vectors come back as tuples and body_states() as a 2-D memoryview of
doubles (rows[i, c]), or numpy arrays with Sim(..., numpy=True) (an ImportError saying so when
numpy is not installed). Every failed call raises a subclass of MastError, one per status
(InvalidArgument, OutOfRange, NotFound, ...; .status is the code, the text the library's
message). An exception raised in a progress callback stops the campaign and is raised again by
mc_run. One Sim is used by one thread at a time (queries may be shared, as in mast.h).
"""

import ctypes
import ctypes.util
import os

__all__ = ["MastError", "InternalError", "InvalidArgument", "InvalidScenario",
           "NumericalFailure", "NotFound", "OutOfRange", "FailedState", "NotAttached",
           "WrongMode", "Cancelled", "IoError", "HostStateNeeded", "Sim", "library", "mc_run",
           "version", "STATE_COLUMNS"]

OK, ERROR, INVALID_ARGUMENT, INVALID_SCENARIO, NUMERICAL_FAILURE = 0, 1, 2, 3, 4
NOT_FOUND, OUT_OF_RANGE, FAILED_STATE, NOT_ATTACHED = 5, 6, 7, 8
WRONG_MODE, CANCELLED, IO_ERROR, HOST_STATE_NEEDED = 9, 10, 11, 12
CREATE_DISPERSED, CREATE_HOST_DRIVEN = 1, 2
FLAG_GEOMETRY, FLAG_CONSTANT_SPHERES, FLAG_GROWING_SPHERES, FLAG_FLYBY = 1, 2, 4, 8
PHASE_COMPOSITE, PHASE_JOINTED, PHASE_RELEASED, PHASE_FREE = 0, 1, 2, 3
GRAVITY_NONE, GRAVITY_POINT_MASS, GRAVITY_J2, GRAVITY_J3 = 0, 1, 2, 3
# the columns of a row of body_states() (MAST_STATE_*)
STATE_COLUMNS = 13
STATE_POS_ECI_M, STATE_VEL_ECI_MPS, STATE_QUAT_BODY_TO_ECI_WXYZ, STATE_RATE_BODY_RADPS = 0, 3, 6, 10

_d3 = ctypes.c_double * 3
_d4 = ctypes.c_double * 4
_d9 = ctypes.c_double * 9


class _BodyState(ctypes.Structure):
    _fields_ = [("pos_eci_m", _d3), ("vel_eci_mps", _d3), ("quat_body_to_eci_wxyz", _d4),
                ("rate_body_radps", _d3)]


class _BodyStateLvlh(ctypes.Structure):
    _fields_ = [("pos_lvlh_m", _d3), ("vel_lvlh_mps", _d3)]


class _Event(ctypes.Structure):
    _fields_ = [("t_s", ctypes.c_double), ("kind", ctypes.c_int32), ("body", ctypes.c_int32),
                ("other", ctypes.c_int32), ("kind_name", ctypes.c_char_p),
                ("detail", ctypes.c_char_p)]


class _Separation(ctypes.Structure):
    _fields_ = [("body", ctypes.c_int32), ("reserved", ctypes.c_int32),
                ("t_command_s", ctypes.c_double), ("t_release_s", ctypes.c_double),
                ("t_free_s", ctypes.c_double), ("t_rail_exit_s", ctypes.c_double),
                ("rel_vel_eci_mps", _d3), ("rel_vel_attachment_mps", _d3),
                ("rate_body_radps", _d3), ("rate_rel_body_radps", _d3),
                ("attachment_drift_m", ctypes.c_double)]


class _Pair(ctypes.Structure):
    _fields_ = [("body_a", ctypes.c_int32), ("body_b", ctypes.c_int32),
                ("active", ctypes.c_int32), ("flags", ctypes.c_uint32),
                ("cog_distance_m", ctypes.c_double), ("surface_distance_m", ctypes.c_double),
                ("surface_exact", ctypes.c_int32), ("reserved", ctypes.c_int32),
                ("range_rate_mps", ctypes.c_double), ("min_surface_m", ctypes.c_double),
                ("t_min_surface_s", ctypes.c_double), ("min_cog_m", ctypes.c_double),
                ("t_min_cog_s", ctypes.c_double)]


class _JointLoad(ctypes.Structure):
    _fields_ = [("t_s", ctypes.c_double), ("body", ctypes.c_int32),
                ("joint_active", ctypes.c_int32), ("force_body_n", _d3),
                ("torque_interface_body_nm", _d3)]


class _CreateOptions(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_uint32), ("flags", ctypes.c_uint32),
                ("seed", ctypes.c_uint64), ("run", ctypes.c_int64),
                # 0.3.0
                ("base_dir", ctypes.c_char_p)]


class _HostReaction(ctypes.Structure):
    _fields_ = [("t0_s", ctypes.c_double), ("t1_s", ctypes.c_double),
                ("impulse_eci_ns", _d3), ("angular_impulse_eci_nms", _d3),
                ("drag_impulse_eci_ns", _d3), ("last_force_eci_n", _d3),
                ("last_torque_eci_nm", _d3), ("last_dt_s", ctypes.c_double)]


class _AocsCommand(ctypes.Structure):
    _fields_ = [("torque_body_nm", _d3), ("thrust_eci_n", _d3),
                ("t_next_tick_s", ctypes.c_double), ("t_burn_end_s", ctypes.c_double)]


class _BodyMass(ctypes.Structure):
    _fields_ = [("mass_kg", ctypes.c_double), ("cog_body_m", _d3),
                ("inertia_cog_body_kgm2", _d9), ("phase", ctypes.c_int32),
                ("reserved", ctypes.c_int32)]


class _Environment(ctypes.Structure):
    _fields_ = [("mu_m3ps2", ctypes.c_double), ("earth_radius_m", ctypes.c_double),
                ("j2", ctypes.c_double), ("j3", ctypes.c_double),
                ("earth_rate_radps", ctypes.c_double), ("gravity_model", ctypes.c_int32),
                ("drag", ctypes.c_int32)]


_PROGRESS = ctypes.CFUNCTYPE(ctypes.c_int32, ctypes.c_void_p, ctypes.c_int64, ctypes.c_int64,
                             ctypes.c_int64)


class _McOptions(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_uint32), ("workers", ctypes.c_int32),
                ("runs", ctypes.c_int64), ("seed", ctypes.c_uint64),
                ("out_dir", ctypes.c_char_p), ("progress", _PROGRESS),
                ("user", ctypes.c_void_p), ("resume", ctypes.c_int32),
                ("reserved", ctypes.c_int32),
                # 0.3.0
                ("flags", ctypes.c_uint32), ("force", ctypes.c_int32),
                ("base_dir", ctypes.c_char_p)]


MC_THREADS = 1  # MAST_MC_THREADS


class _McResult(ctypes.Structure):
    _fields_ = [("runs_done", ctypes.c_int64), ("runs_total", ctypes.c_int64),
                ("collisions", ctypes.c_int64), ("failures", ctypes.c_int64)]


class MastError(RuntimeError):
    """A failed MAST call: .status is the mast_status code, the text the library's message.
    Each status has its subclass (MastError.for_status picks it)."""

    status = None

    def __init__(self, status, message):
        super().__init__("%s: %s" % (_status_name(status), message))
        self.status = status
        self.message = message

    @staticmethod
    def for_status(status, message):
        """The exception of a status: its subclass, or MastError for an unknown code."""
        return _ERRORS.get(status, MastError)(status, message)


class InternalError(MastError):
    """MAST_ERROR: an internal error (an engine exception, out of memory)."""


class InvalidArgument(MastError, ValueError):
    """MAST_INVALID_ARGUMENT: a NULL, non-finite or otherwise bad argument."""


class InvalidScenario(MastError, ValueError):
    """MAST_INVALID_SCENARIO: the scenario does not load (the message lists every rule)."""


class NumericalFailure(MastError):
    """MAST_NUMERICAL_FAILURE: stepping found a NaN or a runaway state; the sim is failed."""


class NotFound(MastError, KeyError):
    """MAST_NOT_FOUND: no body with that name."""

    def __str__(self):
        return RuntimeError.__str__(self)


class OutOfRange(MastError, IndexError):
    """MAST_OUT_OF_RANGE: an index outside 0 .. count-1, or a time before now."""


class FailedState(MastError):
    """MAST_FAILED_STATE: the sim failed numerically earlier; reset() it."""


class NotAttached(MastError):
    """MAST_NOT_ATTACHED: a separation commanded for a body that is not attached."""


class WrongMode(MastError):
    """MAST_WRONG_MODE: the call does not fit the sim's mode (host-driven or not)."""


class Cancelled(MastError):
    """MAST_CANCELLED: the progress callback stopped the campaign."""


class IoError(MastError, OSError):
    """MAST_IO_ERROR: a file or directory could not be read or written, or a campaign
    directory holds a previous campaign (give resume=True or force=True)."""

    def __str__(self):
        return RuntimeError.__str__(self)


class HostStateNeeded(MastError):
    """MAST_HOST_STATE_NEEDED: host-driven mode, nothing prescribed beyond now."""


_ERRORS = {ERROR: InternalError, INVALID_ARGUMENT: InvalidArgument,
           INVALID_SCENARIO: InvalidScenario, NUMERICAL_FAILURE: NumericalFailure,
           NOT_FOUND: NotFound, OUT_OF_RANGE: OutOfRange, FAILED_STATE: FailedState,
           NOT_ATTACHED: NotAttached, WRONG_MODE: WrongMode, CANCELLED: Cancelled,
           IO_ERROR: IoError, HOST_STATE_NEEDED: HostStateNeeded}


def _find_library():
    env = os.environ.get("MAST_LIBRARY")
    if env:
        return env
    here = os.path.dirname(os.path.abspath(__file__))
    for cand in (os.path.join(here, "libmast.so"),
                 os.path.join(here, "..", "..", "build", "libmast.so"),
                 os.path.join(os.getcwd(), "build", "libmast.so")):
        if os.path.exists(cand):
            return cand
    return ctypes.util.find_library("mast") or "libmast.so"


_lib = None


def library():
    """The loaded libmast (loaded on first use), with the prototypes set."""
    global _lib
    if _lib is not None:
        return _lib
    lib = ctypes.CDLL(_find_library())
    P, i32, dbl = ctypes.POINTER, ctypes.c_int32, ctypes.c_double
    sim, st = ctypes.c_void_p, ctypes.c_int
    protos = {
        "mast_version_number": (i32, []),
        "mast_version_string": (ctypes.c_char_p, []),
        "mast_status_name": (ctypes.c_char_p, [st]),
        "mast_create_from_json": (st, [ctypes.c_char_p, P(sim), ctypes.c_char_p, ctypes.c_size_t]),
        "mast_create_from_file": (st, [ctypes.c_char_p, P(sim), ctypes.c_char_p, ctypes.c_size_t]),
        "mast_destroy": (None, [sim]),
        "mast_errmsg": (ctypes.c_char_p, [sim]),
        "mast_reset": (st, [sim]),
        "mast_step": (st, [sim, i32]),
        "mast_advance_to": (st, [sim, dbl]),
        "mast_time": (st, [sim, P(dbl)]),
        "mast_end_time": (st, [sim, P(dbl)]),
        "mast_finished": (st, [sim, P(i32)]),
        "mast_stopped_by_collision": (st, [sim, P(i32)]),
        "mast_body_count": (st, [sim, P(i32)]),
        "mast_body_index": (st, [sim, ctypes.c_char_p, P(i32)]),
        "mast_body_name": (st, [sim, i32, P(ctypes.c_char_p)]),
        "mast_body_state": (st, [sim, i32, P(_BodyState)]),
        "mast_body_state_lvlh": (st, [sim, i32, P(_BodyStateLvlh)]),
        "mast_event_count": (st, [sim, P(i32)]),
        "mast_event": (st, [sim, i32, P(_Event)]),
        "mast_next_event": (st, [sim, P(_Event), P(i32)]),
        "mast_separation_count": (st, [sim, P(i32)]),
        "mast_separation": (st, [sim, i32, P(_Separation)]),
        "mast_pair_count": (st, [sim, P(i32)]),
        "mast_pair": (st, [sim, i32, P(_Pair)]),
        "mast_joint_load_count": (st, [sim, P(i32)]),
        "mast_joint_load": (st, [sim, i32, P(_JointLoad)]),
        "mast_separate_now": (st, [sim, i32]),
        "mast_apply_host_force": (st, [sim, i32, P(dbl), P(dbl)]),
        # 0.2.0
        "mast_create_from_json_ex": (st, [ctypes.c_char_p, P(_CreateOptions), P(sim),
                                          ctypes.c_char_p, ctypes.c_size_t]),
        "mast_create_from_file_ex": (st, [ctypes.c_char_p, P(_CreateOptions), P(sim),
                                          ctypes.c_char_p, ctypes.c_size_t]),
        "mast_dispersion_count": (st, [sim, P(i32)]),
        "mast_dispersion": (st, [sim, i32, P(ctypes.c_char_p), P(dbl)]),
        "mast_run_seed": (st, [sim, P(ctypes.c_uint64)]),
        "mast_set_upper_stage_state": (st, [sim, dbl, P(_BodyState)]),
        "mast_host_driven": (st, [sim, P(i32), P(dbl)]),
        "mast_mc_run_file": (st, [ctypes.c_char_p, P(_McOptions), P(_McResult),
                                  ctypes.c_char_p, ctypes.c_size_t]),
        "mast_mc_run_json": (st, [ctypes.c_char_p, P(_McOptions), P(_McResult),
                                  ctypes.c_char_p, ctypes.c_size_t]),
        # 0.3.0
        "mast_errbuf_needed": (ctypes.c_size_t, []),
        "mast_failed": (st, [sim, P(i32)]),
        "mast_body_states": (st, [sim, i32, ctypes.c_void_p]),
        "mast_apply_host_load_eci": (st, [sim, i32, P(dbl), P(dbl)]),
        "mast_host_reaction": (st, [sim, P(_HostReaction)]),
        "mast_aocs_command": (st, [sim, P(_AocsCommand)]),
        "mast_body_mass": (st, [sim, i32, P(_BodyMass)]),
        "mast_environment": (st, [sim, P(_Environment)]),
    }
    for name, (res, args) in protos.items():
        fn = getattr(lib, name)
        fn.restype = res
        fn.argtypes = args
    _lib = lib
    return lib


def _status_name(status):
    try:
        return library().mast_status_name(status).decode()
    except OSError:
        return "status %d" % status


def version():
    """The library's version string, e.g. "0.1.0"."""
    return library().mast_version_string().decode()


class Sim:
    """One simulation (a mast_sim handle). Close it with close() or use it in a with block."""

    def __init__(self, handle, use_numpy=False):
        self._h = handle
        self._np = _numpy() if use_numpy else None
        self._names = None
        self._n = None

    @classmethod
    def from_json(cls, text, numpy=False, seed=None, run=None, host_driven=False, base_dir=None):
        """From JSON text. seed and run (both or neither): Monte Carlo draw `run` of the
        campaign seed `seed`, as run `run` of `mast mc --seed seed`. host_driven: the host
        prescribes the upper stage's state (set_upper_stage_state). base_dir: the folder the
        files the text names (its AOCS file) are read from (default: the working directory)."""
        use_np = _numpy() if numpy else None  # before creating: a clear error, no leak
        return cls(cls._create(library().mast_create_from_json_ex, text, seed, run, host_driven,
                               base_dir), use_np is not None)

    @classmethod
    def from_file(cls, path, numpy=False, seed=None, run=None, host_driven=False, base_dir=None):
        """From a scenario file; the options as from_json (base_dir: instead of the file's
        folder)."""
        use_np = _numpy() if numpy else None
        return cls(cls._create(library().mast_create_from_file_ex, os.fspath(path), seed, run,
                               host_driven, base_dir), use_np is not None)

    @staticmethod
    def _create(fn, arg, seed=None, run=None, host_driven=False, base_dir=None):
        if (seed is None) != (run is None):
            raise ValueError("give both seed and run for a Monte Carlo draw, or neither")
        opt = _CreateOptions(ctypes.sizeof(_CreateOptions), 0, 0, 0, None)
        if seed is not None:
            opt.flags |= CREATE_DISPERSED
            opt.seed, opt.run = int(seed), int(run)
        if host_driven:
            opt.flags |= CREATE_HOST_DRIVEN
        if base_dir is not None:
            opt.base_dir = os.fspath(base_dir).encode()
        h = ctypes.c_void_p()
        err = ctypes.create_string_buffer(1 << 16)
        st = fn(arg.encode(), ctypes.byref(opt), ctypes.byref(h), err, len(err))
        if st != OK:
            raise MastError.for_status(st, err.value.decode(errors="replace").strip())
        return h

    def close(self):
        if self._h:
            library().mast_destroy(self._h)
            self._h = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    # --- helpers
    def _check(self, st):
        if st != OK:
            raise MastError.for_status(st, library().mast_errmsg(self._h).decode(errors="replace"))

    def _body(self, body):
        """A body index from an index or a name."""
        if isinstance(body, str):
            return self.body_index(body)
        return int(body)

    def _get(self, fn, ctype, *args):
        out = ctype()
        self._check(fn(self._h, *args, ctypes.byref(out)))
        return out

    def _vec(self, arr):
        v = tuple(arr)
        return self._np.array(v) if self._np is not None else v

    def _struct(self, s):
        d = {}
        for name, _ in s._fields_:
            if name == "reserved":
                continue
            v = getattr(s, name)
            if isinstance(v, ctypes.Array):
                v = self._vec(v)
            elif isinstance(v, bytes):
                v = v.decode(errors="replace")
            d[name] = v
        return d

    # --- stepping
    def reset(self):
        self._check(library().mast_reset(self._h))

    def step(self, n=1):
        self._check(library().mast_step(self._h, n))

    def advance_to(self, t_s):
        self._check(library().mast_advance_to(self._h, float(t_s)))

    @property
    def time(self):
        return self._get(library().mast_time, ctypes.c_double).value

    @property
    def end_time(self):
        return self._get(library().mast_end_time, ctypes.c_double).value

    @property
    def finished(self):
        return bool(self._get(library().mast_finished, ctypes.c_int32).value)

    @property
    def stopped_by_collision(self):
        return bool(self._get(library().mast_stopped_by_collision, ctypes.c_int32).value)

    @property
    def failed(self):
        """True after a numerical failure, until reset()."""
        return bool(self._get(library().mast_failed, ctypes.c_int32).value)

    # --- bodies
    @property
    def body_count(self):
        # fixed for a sim (its scenario's bodies)
        if self._n is None:
            self._n = self._get(library().mast_body_count, ctypes.c_int32).value
        return self._n

    def body_index(self, name):
        return self._get(library().mast_body_index, ctypes.c_int32, name.encode()).value

    def body_name(self, index):
        return self._get(library().mast_body_name, ctypes.c_char_p, int(index)).value.decode()

    @property
    def body_names(self):
        if self._names is None:
            self._names = [self.body_name(i) for i in range(self.body_count)]
        return list(self._names)

    def body_state(self, body):
        """dict: pos_eci_m, vel_eci_mps, quat_body_to_eci_wxyz (w, x, y, z), rate_body_radps.
        body: an index or a name."""
        return self._struct(self._get(library().mast_body_state, _BodyState, self._body(body)))

    def body_states(self, out=None):
        """Every body's state in one call: n rows of STATE_COLUMNS (13) doubles, pos_eci_m (0-2),
        vel_eci_mps (3-5), quat_body_to_eci_wxyz (6-9), rate_body_radps (10-12); row i is body
        i. A numpy array (n, 13) with numpy=True (into out, when given: a C-contiguous float64
        array of that shape), else a 2-D memoryview (rows[i, c]; .tolist() for lists). The
        array is filled anew by each call without out; with out, out itself is returned."""
        n = self.body_count
        if out is not None:
            if self._np is None:
                raise TypeError("body_states(out=...) takes a numpy array (Sim(..., numpy=True))")
            if out.shape != (n, STATE_COLUMNS) or out.dtype != self._np.float64 or \
                    not out.flags["C_CONTIGUOUS"]:
                raise ValueError("out must be a C-contiguous float64 array of shape (%d, %d)"
                                 % (n, STATE_COLUMNS))
            self._check(library().mast_body_states(self._h, n, out.ctypes.data))
            return out
        if self._np is not None:
            a = self._np.empty((n, STATE_COLUMNS))
            self._check(library().mast_body_states(self._h, n, a.ctypes.data))
            return a
        rows = (ctypes.c_double * (n * STATE_COLUMNS))()
        self._check(library().mast_body_states(self._h, n, ctypes.addressof(rows)))
        return memoryview(rows).cast("B").cast("d", (n, STATE_COLUMNS))

    def body_state_lvlh(self, body):
        """dict: pos_lvlh_m, vel_lvlh_mps relative to the upper stage in its LVLH frame."""
        return self._struct(self._get(library().mast_body_state_lvlh, _BodyStateLvlh,
                                      self._body(body)))

    def body_mass(self, body):
        """dict: mass_kg, cog_body_m, inertia_cog_body_kgm2 (9, row-major), phase
        (PHASE_COMPOSITE, PHASE_JOINTED, PHASE_RELEASED, PHASE_FREE)."""
        return self._struct(self._get(library().mast_body_mass, _BodyMass, self._body(body)))

    def environment(self):
        """dict: mu_m3ps2, earth_radius_m, j2, j3, earth_rate_radps, gravity_model (GRAVITY_*),
        drag (0/1)."""
        return self._struct(self._get(library().mast_environment, _Environment))

    def aocs_command(self):
        """dict: torque_body_nm and thrust_eci_n in force now, t_next_tick_s, t_burn_end_s."""
        return self._struct(self._get(library().mast_aocs_command, _AocsCommand))

    def host_reaction(self):
        """Host-driven mode: dict of the joints' and springs' reaction on the upper stage (and
        the drag) since the last set_upper_stage_state (mast_host_reaction)."""
        return self._struct(self._get(library().mast_host_reaction, _HostReaction))

    # --- records
    def _list(self, count_fn, item_fn, ctype):
        n = self._get(count_fn, ctypes.c_int32).value
        return [self._struct(self._get(item_fn, ctype, k)) for k in range(n)]

    def events(self):
        return self._list(library().mast_event_count, library().mast_event, _Event)

    def new_events(self):
        """The events since the last call (a cursor kept by the library)."""
        out, ev, got = [], _Event(), ctypes.c_int32()
        while True:
            self._check(library().mast_next_event(self._h, ctypes.byref(ev), ctypes.byref(got)))
            if not got.value:
                return out
            out.append(self._struct(ev))

    def separations(self):
        return self._list(library().mast_separation_count, library().mast_separation,
                          _Separation)

    def pairs(self):
        return self._list(library().mast_pair_count, library().mast_pair, _Pair)

    def joint_loads(self):
        return self._list(library().mast_joint_load_count, library().mast_joint_load,
                          _JointLoad)

    # --- host commands
    def separate_now(self, body):
        self._check(library().mast_separate_now(self._h, self._body(body)))

    def apply_host_force(self, body, force_eci_n=None, torque_body_nm=None):
        """A load over the next step: force (ECI, through the CoG), torque (body axes)."""
        f = _d3(*force_eci_n) if force_eci_n is not None else None
        t = _d3(*torque_body_nm) if torque_body_nm is not None else None
        self._check(library().mast_apply_host_force(self._h, self._body(body), f, t))

    def apply_host_load_eci(self, body, force_eci_n=None, torque_eci_nm=None):
        """A load over the next step: force and torque about the CoG, both ECI axes."""
        f = _d3(*force_eci_n) if force_eci_n is not None else None
        t = _d3(*torque_eci_nm) if torque_eci_nm is not None else None
        self._check(library().mast_apply_host_load_eci(self._h, self._body(body), f, t))

    # --- a Monte Carlo draw
    def dispersions(self):
        """The dispersed values of the draw: a dict name -> value, in draw order (names as in
        the runs.csv header); empty without seed/run."""
        n = self._get(library().mast_dispersion_count, ctypes.c_int32).value
        out = {}
        for k in range(n):
            name, value = ctypes.c_char_p(), ctypes.c_double()
            self._check(library().mast_dispersion(self._h, k, ctypes.byref(name),
                                                  ctypes.byref(value)))
            out[name.value.decode()] = value.value
        return out

    @property
    def run_seed(self):
        """The run's own seed (runs.csv column seed), 0 without seed/run."""
        return self._get(library().mast_run_seed, ctypes.c_uint64).value

    # --- host-driven mode
    @property
    def host_driven(self):
        on, until = ctypes.c_int32(), ctypes.c_double()
        self._check(library().mast_host_driven(self._h, ctypes.byref(on), ctypes.byref(until)))
        return bool(on.value)

    def set_upper_stage_state(self, t_s, pos_eci_m, vel_eci_mps, quat_body_to_eci_wxyz,
                              rate_body_radps):
        """Prescribes the upper stage's state (its own CoG, as body_state(0)) at t_s."""
        s = _BodyState(_d3(*pos_eci_m), _d3(*vel_eci_mps), _d4(*quat_body_to_eci_wxyz),
                       _d3(*rate_body_radps))
        self._check(library().mast_set_upper_stage_state(self._h, float(t_s), ctypes.byref(s)))


def _numpy():
    try:
        import numpy
    except ImportError as e:
        raise ImportError("mast: numpy=True needs numpy, which this Python cannot import (%s); "
                          "install it (Debian: apt install python3-numpy; or pip install numpy), "
                          "or use numpy=False (tuples and memoryviews)" % e) from e
    return numpy


def mc_run(scenario, runs, seed, out_dir, workers=0, progress=None, resume=False, json_text=None,
           threads=False, force=False, base_dir=None):
    """A batch Monte Carlo campaign (as `mast mc`) of a scenario file (or of json_text when
    scenario is None) into out_dir. progress(done, total, collisions) is called after each
    row; a true return value stops the campaign (Cancelled; out_dir then holds the complete
    rows so far, resume=True continues), and an exception it raises stops it too and is raised
    again here. An out_dir holding a previous campaign is refused (IoError) unless resume=True
    or force=True (replace it). threads=True runs the workers as threads of this process
    instead of forked processes (the same results). base_dir: where the files the scenario
    names are read from. Returns a dict of counts."""
    cb = _PROGRESS(0)
    raised = []
    if progress is not None:
        def _cb(_user, done, total, collisions):
            try:
                return 1 if progress(done, total, collisions) else 0
            except BaseException as e:  # stops the campaign; raised again below
                raised.append(e)
                return 1
        cb = _PROGRESS(_cb)
    opt = _McOptions(ctypes.sizeof(_McOptions), int(workers), int(runs), int(seed),
                     os.fspath(out_dir).encode(), cb, None, 1 if resume else 0, 0,
                     MC_THREADS if threads else 0, 1 if force else 0,
                     os.fspath(base_dir).encode() if base_dir is not None else None)
    res = _McResult()
    err = ctypes.create_string_buffer(1 << 16)
    if scenario is not None:
        st = library().mast_mc_run_file(os.fspath(scenario).encode(), ctypes.byref(opt),
                                        ctypes.byref(res), err, len(err))
    else:
        st = library().mast_mc_run_json(json_text.encode(), ctypes.byref(opt), ctypes.byref(res),
                                        err, len(err))
    if raised:
        raise raised[0]
    if st != OK:
        raise MastError.for_status(st, err.value.decode(errors="replace").strip())
    return {"runs_done": res.runs_done, "runs_total": res.runs_total,
            "collisions": res.collisions, "failures": res.failures}
