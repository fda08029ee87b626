#!/usr/bin/python3
"""21 free bodies under J3 for 6000 s: MAST against an independent Cowell propagation with
scipy's DOP853 (rtol 1e-13) of the same initial states (issue 16's target: at least 100 times
faster, agreeing within 1 mm).

The scenario (written by this script): an upper stage on the paper's Table 4 orbit (800 km,
i = 98.696 deg) and 20 free payloads around it (5 to 400 m away in LVLH, 0.05 to 1 m/s, body
rates 0 to 3 deg/s), J3, no drag, clearance monitoring on. MAST's run is timed as a process
(user + system CPU of `mast run`, outputs included) and the scipy propagation as CPU time of
this process (translation only: DOP853 does not integrate the attitude), and MAST through its
C ABI as well (the Python module, in-process CPU of one run to the end, no outputs). The
initial states for scipy are MAST's at t = 0 in full precision (through the C ABI: the 9
decimals of trajectory.csv's velocities alone would move the bodies ~1e-5 m in 6000 s); the
positions are compared every 60 s. The J3 acceleration here is written from the potential (and checked against
its finite-difference gradient), not taken from MAST.

Usage: bench/free_bodies_scipy.py --mast build/mast [--runs 5] [--out FILE.json]
(MAST_LIBRARY=path/libmast.so if the module does not find build/libmast.so)
"""
import argparse
import json
import math
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "bindings_c",
                                "python"))
import mast  # noqa: E402

MU = 3.986004418e14
RE = 6378137.0
J2 = 1.08262668355e-3
J3 = -2.53265648533e-6


def potential(r):
    x, y, z = r
    rn = math.sqrt(x * x + y * y + z * z)
    s = z / rn
    p2 = 0.5 * (3 * s * s - 1)
    p3 = 0.5 * (5 * s ** 3 - 3 * s)
    return MU / rn * (1 - J2 * (RE / rn) ** 2 * p2 - J3 * (RE / rn) ** 3 * p3)


def accel(pos):
    """pos: (3, n) array -> (3, n) accelerations (point mass + J2 + J3)."""
    x, y, z = pos
    r2 = x * x + y * y + z * z
    r = np.sqrt(r2)
    zr2 = z * z / r2
    a_pm = -MU / (r2 * r)
    k2 = -1.5 * J2 * MU * RE ** 2 / r2 ** 2 / r
    k3 = -2.5 * J3 * MU * RE ** 3 / (r2 ** 3 * r)
    ax = a_pm * x + k2 * x * (1 - 5 * zr2) + k3 * x * (3 * z - 7 * z ** 3 / r2)
    ay = a_pm * y + k2 * y * (1 - 5 * zr2) + k3 * y * (3 * z - 7 * z ** 3 / r2)
    az = (a_pm * z + k2 * z * (3 - 5 * zr2) +
          k3 * (6 * z * z - 7 * z ** 4 / r2 - 0.6 * r2))
    return np.array([ax, ay, az])


def check_accel():
    # the acceleration is the gradient of the potential (central differences)
    for r in ([7.0e6, 1.0e6, 2.5e6], [1.2e6, -3.0e6, 6.2e6], [-4.0e6, 5.0e6, -3.0e6]):
        a = accel(np.array(r).reshape(3, 1))[:, 0]
        h = 1.0
        g = []
        for i in range(3):
            rp = list(r); rm = list(r)
            rp[i] += h; rm[i] -= h
            g.append((potential(rp) - potential(rm)) / (2 * h))
        err = max(abs(a[i] - g[i]) for i in range(3))
        if err > 1e-8:
            sys.exit("J3 acceleration does not match the potential's gradient: %g" % err)


def scenario():
    payloads = []
    for i in range(20):
        ang = 2 * math.pi * i / 20
        dist = 5.0 + 20.0 * i
        payloads.append({
            "name": "free_%02d" % i,
            "mass_kg": 5.0 + i,
            "moi_kgm2": [0.1 + 0.01 * i, 0.12 + 0.01 * i, 0.08 + 0.01 * i],
            "shapes": [{"type": "box", "size_m": [0.3, 0.3, 0.4]}],
            "initial_lvlh": {
                "pos_m": [dist * math.cos(ang), dist * math.sin(ang), 0.3 * dist * math.sin(2 * ang)],
                "vel_mps": [0.05 + 0.05 * (i % 20), -0.02 * (i % 7), 0.01 * (i % 5)],
                "rate_body_dps": [0.15 * (i % 4), 0.1 * (i % 3), 3.0 * (i % 2)]}})
    return {
        "schema_version": 1,
        "name": "free_bodies_21",
        "description": "bench/free_bodies_scipy.py: 20 free payloads around an upper stage, J3.",
        "simulation": {"t_end_s": 6000, "output_dt_s": 60,
                       "step": {"coast_dt_s": 1.0},
                       "environment": {"gravity_model": "j3"}},
        "upper_stage": {
            "name": "upper_stage", "mass_kg": 1200, "moi_kgm2": [1500, 1550, 1200],
            "shapes": [{"type": "cylinder", "radius_m": 1.0, "height_m": 2.0}],
            "initial": {"orbit": {"altitude_m": 800000, "eccentricity": 0,
                                  "inclination_deg": 98.696, "raan_deg": 0,
                                  "arg_latitude_deg": 0},
                        "attitude": {"frame": "lvlh", "quat_body_to_frame_wxyz": [1, 0, 0, 0]},
                        "rate_body_dps": [0, 0, 0.5]}},
        "payloads": payloads}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mast", default="build/mast")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--out", default="")
    a = ap.parse_args()
    check_accel()
    work = tempfile.mkdtemp(prefix="mast_free21_", dir=os.environ.get("TMPDIR"))
    scen = os.path.join(work, "free_bodies_21.json")
    with open(scen, "w") as f:
        json.dump(scenario(), f, indent=1)
    cpu = []
    for k in range(a.runs):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run([a.mast, "run", scen, "--out", os.path.join(work, "out"), "--force"],
                       check=True, stdout=subprocess.DEVNULL)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu.append((after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime))
    times = [60.0 * k for k in range(101)]
    traj = {}
    with mast.Sim.from_file(scen) as sim:
        bodies = sim.body_names
        for t in times:
            if t > 0:
                sim.advance_to(t)
            traj[t] = {b: (list(sim.body_state(b)["pos_eci_m"]), list(sim.body_state(b)["vel_eci_mps"]))
                       for b in bodies}
    abi_cpu = []
    for k in range(a.runs):
        with mast.Sim.from_file(scen) as sim:
            c0 = time.process_time()
            sim.advance_to(times[-1])
            abi_cpu.append(time.process_time() - c0)
    y0 = []
    for b in bodies:
        p, v = traj[0.0][b]
        y0 += p + v
    n = len(bodies)

    def rhs(t, y):
        s = y.reshape(n, 6).T
        acc = accel(s[0:3])
        return np.vstack([s[3:6], acc]).T.reshape(-1)

    scipy_cpu = []
    for k in range(max(1, a.runs // 2)):
        c0 = time.process_time()
        sol = solve_ivp(rhs, (0.0, times[-1]), np.array(y0), method="DOP853", rtol=1e-13,
                        atol=1e-9, t_eval=times)
        scipy_cpu.append(time.process_time() - c0)
    if not sol.success:
        sys.exit("scipy: " + sol.message)
    worst = 0.0
    worst_at = None
    for j, t in enumerate(times):
        for i, b in enumerate(bodies):
            d = math.dist(sol.y[6 * i:6 * i + 3, j], traj[t][b][0])
            if d > worst:
                worst, worst_at = d, (b, t)
    mast_s = statistics.median(cpu)
    scipy_s = statistics.median(scipy_cpu)
    abi_s = statistics.median(abi_cpu)
    res = {"bodies": n, "t_end_s": times[-1], "mast_cpu_s": mast_s, "mast_cpu_runs_s": cpu,
           "mast_c_abi_cpu_s": abi_s, "speedup_c_abi": scipy_s / abi_s,
           "scipy_dop853_cpu_s": scipy_s, "scipy_rhs_evaluations": int(sol.nfev),
           "speedup": scipy_s / mast_s, "largest_position_difference_m": worst,
           "at": {"body": worst_at[0], "t_s": worst_at[1]} if worst_at else None}
    print(json.dumps(res, indent=1))
    if a.out:
        with open(a.out, "w") as f:
            json.dump(res, f, indent=1)


if __name__ == "__main__":
    main()
