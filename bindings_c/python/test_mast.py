"""Tests of the Python module over ABI 0.3.0 (issue 20 point 8): bodies by name or index, all
states in one call (numpy or a memoryview), an exception class per status under one base,
callback exceptions raised again, numpy=True without numpy a clear ImportError, force for a
campaign directory that holds one, the failed flag.

usage: python3 test_mast.py SOURCE_DIR WORK_DIR   (MAST_LIBRARY=/path/to/libmast.so)
"""

import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mast  # noqa: E402


def expect(exc, fn):
    try:
        fn()
    except exc as e:
        return e
    raise AssertionError("%s not raised" % exc.__name__)


def have_numpy():
    try:
        import numpy  # noqa: F401
        return True
    except ImportError:
        return False


def bodies_and_states(demo):
    with mast.Sim.from_file(demo) as sim:
        sim.advance_to(1300.5)
        names = sim.body_names
        # by name or by index: the same state
        for i, name in enumerate(names):
            assert sim.body_state(name) == sim.body_state(i), name
        # all states in one call: row i is body_state(i), column by column
        rows = sim.body_states()
        assert rows.shape == (len(names), mast.STATE_COLUMNS)
        for i in range(len(names)):
            s = sim.body_state(i)
            row = [float(rows[i, c]) for c in range(mast.STATE_COLUMNS)]
            assert row == list(s["pos_eci_m"]) + list(s["vel_eci_mps"]) + \
                list(s["quat_body_to_eci_wxyz"]) + list(s["rate_body_radps"]), i
        m = sim.body_mass(names[1])
        assert m["mass_kg"] > 0 and len(m["inertia_cog_body_kgm2"]) == 9
        env = sim.environment()
        assert env["gravity_model"] == mast.GRAVITY_J3 and env["mu_m3ps2"] == 3.986004418e14
        # one class per status, all MastError, with the status and the message
        e = expect(mast.NotFound, lambda: sim.body_state("no_such_body"))
        assert isinstance(e, mast.MastError) and isinstance(e, KeyError)
        assert e.status == mast.NOT_FOUND and "no_such_body" in str(e)
        e = expect(mast.OutOfRange, lambda: sim.body_state(99))
        assert isinstance(e, IndexError) and e.status == mast.OUT_OF_RANGE
        e = expect(mast.InvalidArgument, lambda: sim.advance_to(float("nan")))
        assert e.status == mast.INVALID_ARGUMENT
        expect(mast.OutOfRange, lambda: sim.advance_to(10.0))
        expect(mast.NotAttached, lambda: sim.separate_now(0))
        assert not sim.failed
    e = expect(mast.InvalidScenario, lambda: mast.Sim.from_json("{ not json"))
    assert e.status == mast.INVALID_SCENARIO and isinstance(e, mast.MastError)
    print("bodies by name, body_states, one exception class per status: ok")


def numpy_or_not(demo):
    if have_numpy():
        import numpy
        with mast.Sim.from_file(demo, numpy=True) as sim:
            a = sim.body_states()
            assert isinstance(a, numpy.ndarray) and a.shape == (sim.body_count, 13)
            out = numpy.zeros((sim.body_count, 13))
            assert sim.body_states(out) is out and (out == a).all()
            expect(ValueError, lambda: sim.body_states(numpy.zeros((2, 13))))
        print("numpy: arrays from body_states")
    else:
        e = expect(ImportError, lambda: mast.Sim.from_file(demo, numpy=True))
        assert "numpy=True needs numpy" in str(e) and "install" in str(e), str(e)
        print("numpy missing: numpy=True says so:", str(e).split(";")[0])


def host_driven(mc_small):
    with mast.Sim.from_file(mc_small, host_driven=True) as sim:
        e = expect(mast.HostStateNeeded, lambda: sim.step())
        assert e.status == mast.HOST_STATE_NEEDED
        expect(mast.WrongMode, lambda: sim.apply_host_force(0, (1.0, 0.0, 0.0)))
        r = sim.host_reaction()
        assert r["t0_s"] == 0.0 and r["t1_s"] == 0.0
        s = sim.body_state(0)
        sim.set_upper_stage_state(0.5, s["pos_eci_m"], s["vel_eci_mps"],
                                  s["quat_body_to_eci_wxyz"], s["rate_body_radps"])
        sim.advance_to(0.5)
        assert sim.time == 0.5
    print("host-driven: HostStateNeeded, WrongMode, host_reaction: ok")


def campaigns(mc_small, work):
    out = os.path.join(work, "py_mc")
    shutil.rmtree(out, ignore_errors=True)

    class Stop(Exception):
        pass

    def boom(done, total, collisions):
        raise Stop("from the callback at %d" % done)

    # the callback's own exception, not a Cancelled
    e = expect(Stop, lambda: mast.mc_run(mc_small, runs=3, seed=3, out_dir=out, workers=1,
                                         progress=boom, threads=True))
    assert "from the callback at 1" in str(e)
    # a directory with a campaign: refused, then resumed, then replaced with force
    e = expect(mast.IoError, lambda: mast.mc_run(mc_small, runs=3, seed=3, out_dir=out,
                                                 workers=1, threads=True))
    assert "previous campaign" in str(e) and isinstance(e, OSError)
    res = mast.mc_run(mc_small, runs=3, seed=3, out_dir=out, workers=1, threads=True, resume=True)
    assert res["runs_done"] == 3
    res = mast.mc_run(mc_small, runs=2, seed=4, out_dir=out, workers=1, threads=True, force=True)
    assert res["runs_done"] == 2
    e = expect(mast.Cancelled, lambda: mast.mc_run(mc_small, runs=3, seed=3, out_dir=out,
                                                   workers=1, threads=True, force=True,
                                                   progress=lambda d, t, c: True))
    assert e.status == mast.CANCELLED
    print("campaigns: callback exception raised again, IoError without force, force: ok")


if __name__ == "__main__":
    src, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    demo = os.path.join(src, "scenarios", "separation_demo.json")
    mc_small = os.path.join(src, "test", "c_api", "mc_small.json")
    bodies_and_states(demo)
    numpy_or_not(demo)
    host_driven(mc_small)
    campaigns(mc_small, work)
    print("ok")
