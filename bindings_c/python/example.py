"""Example: run a scenario through the C ABI from Python, print the separations and the
minimum clearance, and check the error handling; then one Monte Carlo draw of a dispersed
scenario with its dispersed values, and a tiny batch campaign with a progress print.

usage: python3 example.py scenario.json [dispersed_scenario.json out_dir]
       (MAST_LIBRARY=/path/to/libmast.so if not found)
"""

import math
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mast  # noqa: E402


def main(path):
    print("MAST", mast.version())
    with mast.Sim.from_file(path) as sim:
        names = sim.body_names
        # the host's loop: one step at a time, the new events as they come
        while not sim.finished:
            sim.step()
            for ev in sim.new_events():
                if ev["kind_name"] in ("free_flight", "collision"):
                    print("  %10.4f s  %-12s %s" % (ev["t_s"], ev["kind_name"], names[ev["body"]]))
        for s in sim.separations():
            v = s["rel_vel_attachment_mps"]
            print("  %-24s free at %9.4f s, dv_attachment [%.4f %.4f %.4f] m/s"
                  % (names[s["body"]], s["t_free_s"], v[0], v[1], v[2]))
        active = [p for p in sim.pairs() if p["active"]]
        best = min(active, key=lambda p: p["min_surface_m"])
        print("end at %.3f s; minimum clearance %.6f m between %s and %s"
              % (sim.time, best["min_surface_m"], names[best["body_a"]], names[best["body_b"]]))
        assert sim.time == sim.end_time or sim.stopped_by_collision
        assert math.isfinite(best["min_surface_m"]) and best["min_surface_m"] > 0

        # errors come back as exceptions with the status and the message
        for bad in (lambda: sim.body_index("nope"), lambda: sim.body_state(99),
                    lambda: sim.advance_to(float("nan"))):
            try:
                bad()
                raise AssertionError("no error")
            except mast.MastError as e:
                print("  expected error:", e)
    try:
        mast.Sim.from_json("{ not json")
        raise AssertionError("no error")
    except mast.MastError as e:
        assert e.status == mast.INVALID_SCENARIO
        print("  expected error:", str(e).splitlines()[0])


def monte_carlo(path, out_dir):
    # one dispersed draw: run 2 of the campaign with seed 7, its drawn values for the log
    with mast.Sim.from_file(path, seed=7, run=2) as sim:
        print("run 2 of seed 7 (run seed %d):" % sim.run_seed)
        drawn = sim.dispersions()
        for name, value in drawn.items():
            print("  %-32s %.6g" % (name, value))
        sim.advance_to(sim.end_time)
        best = min((p for p in sim.pairs() if p["active"]), key=lambda p: p["min_surface_m"])
        print("  minimum clearance %.6f m" % best["min_surface_m"])
    assert drawn, "the scenario has dispersions"

    # a tiny batch campaign, with a progress print
    shutil.rmtree(out_dir, ignore_errors=True)
    seen = []

    def progress(done, total, collisions):
        seen.append(done)
        print("  campaign: %d/%d runs, %d collisions" % (done, total, collisions))

    res = mast.mc_run(path, runs=4, seed=7, out_dir=out_dir, workers=2, progress=progress)
    assert res["runs_done"] == 4 and seen == [1, 2, 3, 4]
    with open(os.path.join(out_dir, "runs.csv")) as f:
        rows = f.read().splitlines()
    header, row2 = rows[0].split(","), rows[3].split(",")
    # the campaign's row 2 holds the values of the draw above
    for name, value in drawn.items():
        assert float(row2[header.index(name)]) == value, name
    print("  runs.csv row 2 holds the draw's values")

    # stopping it from the callback
    shutil.rmtree(out_dir, ignore_errors=True)
    try:
        mast.mc_run(path, runs=4, seed=7, out_dir=out_dir, workers=1,
                    progress=lambda done, total, collisions: done >= 1)
        raise AssertionError("not cancelled")
    except mast.MastError as e:
        assert e.status == mast.CANCELLED
        print("  expected:", e)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "scenarios/separation_demo.json")
    if len(sys.argv) > 3:
        monte_carlo(sys.argv[2], sys.argv[3])
    print("ok")
