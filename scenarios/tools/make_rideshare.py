#!/usr/bin/env python3
"""Writes scenarios/rideshare_N.json: a rideshare flight of N payloads (issue 16).

N small satellites sit on rings around a cylindrical upper stage (up to 15 per ring, the
rings 0.45 m apart along the stage's axis), each on a lateral stroke spring along the
outward radial normal. One is released every 20 s from t = 100 s, in an order that spreads
consecutive releases over the rings and around them (ring k mod R, then every seventh slot),
and the flight is followed to 6000 s under J3 gravity with the clearance monitor on (its
defaults). Masses, inertias, springs and geometry are hypothetical values chosen here; the
pre-separation window is 0.1 s (the joint loads are not the question of this scenario, and the
springs act for about 50 ms). Run it from anywhere:
    python3 scenarios/tools/make_rideshare.py            # rideshare_150.json
    python3 scenarios/tools/make_rideshare.py 50 --out /tmp/rideshare_50.json
"""
import argparse
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.dirname(HERE)

PER_RING = 15
RING_PITCH_M = 0.45
STAGE_RADIUS_M = 1.2
SAT = {"size_m": [0.3, 0.3, 0.4], "mass_kg": 20.0}  # z: outward, origin at the interface face


def box_moi(m, a, b, c):
    return [round(m * (b * b + c * c) / 12, 9), round(m * (a * a + c * c) / 12, 9),
            round(m * (a * a + b * b) / 12, 9)]


def quat_z_to(n):
    # the rotation that takes +z to the radial direction n = (cos a, sin a, 0): 90 deg about
    # the axis z x n
    ax = (-n[1], n[0], 0.0)
    h = math.pi / 4
    return [round(math.cos(h), 12), round(math.sin(h) * ax[0], 12), round(math.sin(h) * ax[1], 12), 0.0]


def scenario(n):
    rings = max(1, math.ceil(n / PER_RING))
    height = rings * RING_PITCH_M + 0.6
    z0 = -(rings - 1) * RING_PITCH_M / 2
    upper = {
        "name": "upper_stage",
        "mass_kg": 1500.0,
        "cog_body_m": [0, 0, 0],
        "moi_kgm2": [round(1500 * (3 * STAGE_RADIUS_M ** 2 + height ** 2) / 12, 3),
                     round(1500 * (3 * STAGE_RADIUS_M ** 2 + height ** 2) / 12, 3),
                     round(1500 * STAGE_RADIUS_M ** 2 / 2, 3)],
        "longitudinal_axis_body": [0, 0, 1],
        "shapes": [{"type": "cylinder", "radius_m": STAGE_RADIUS_M, "height_m": round(height, 6),
                    "pos_m": [0, 0, 0]}],
        "initial": {
            "orbit": {"altitude_m": 550000, "eccentricity": 0, "inclination_deg": 97.6,
                      "raan_deg": 0, "arg_latitude_deg": 0},
            "attitude": {"frame": "lvlh", "quat_body_to_frame_wxyz": [1, 0, 0, 0]},
            "rate_body_dps": [0.0, 0.2, 0.0],
        },
    }
    payloads, times = [], []
    slots = {}
    for k in range(n):
        ring = k % rings
        j = slots.get(ring, 0)
        slots[ring] = j + 1
        # the ring's 15 slots, taken 7 apart (7 and 15 are coprime), the rings half a slot apart
        a = 2 * math.pi * ((j * 7) % PER_RING + 0.5 * (ring % 2)) / PER_RING
        normal = [round(math.cos(a), 12), round(math.sin(a), 12), 0.0]
        point = [round(STAGE_RADIUS_M * normal[0], 9), round(STAGE_RADIUS_M * normal[1], 9),
                 round(z0 + ring * RING_PITCH_M, 9)]
        sx, sy, sz = SAT["size_m"]
        t_sep = 100 + 20 * k
        times.append(t_sep)
        payloads.append({
            "name": "sat_%03d" % k,
            "mass_kg": SAT["mass_kg"],
            "cog_body_m": [0, 0, sz / 2],
            "moi_kgm2": box_moi(SAT["mass_kg"], sx, sy, sz),
            "shapes": [{"type": "box", "size_m": [sx, sy, sz], "pos_m": [0, 0, sz / 2]}],
            "attachment": {"point_us_m": point, "normal_us": normal,
                           "quat_payload_to_us_wxyz": quat_z_to(normal),
                           "interface_radius_m": 0.15},
            "separation": {"t_sep_s": t_sep, "type": "lateral", "actuators": [
                {"model": "stroke", "f_k_n": 100.0, "k_npm": 1000.0, "stroke_m": 0.05}]},
        })
    return {
        "schema_version": 1,
        "name": "rideshare_%d" % n,
        "description": ("A rideshare flight (issue 16): %d payloads of 20 kg on %d rings around a "
                        "cylindrical upper stage (radius 1.2 m), each released on a lateral stroke "
                        "spring along its outward radial normal, one every 20 s from 100 s to %d s; "
                        "550 km sun-synchronous orbit, J3, clearance monitoring to 6000 s. Masses, "
                        "inertias, springs and geometry are hypothetical; made by "
                        "scenarios/tools/make_rideshare.py." % (n, rings, times[-1])),
        "simulation": {
            "t_end_s": 6000,
            "output_dt_s": 60,
            "step": {"coast_dt_s": 1.0, "separation_dt_s": 0.001, "pre_separation_window_s": 0.1},
            "environment": {"gravity_model": "j3"},
        },
        "upper_stage": upper,
        "payloads": payloads,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("n", nargs="?", type=int, default=150, help="payloads (default 150)")
    ap.add_argument("--out", help="the file to write (default scenarios/rideshare_N.json)")
    args = ap.parse_args()
    path = args.out or os.path.join(OUT, "rideshare_%d.json" % args.n)
    with open(path, "w") as f:
        json.dump(scenario(args.n), f, indent=1)
        f.write("\n")
    print("wrote", path)


if __name__ == "__main__":
    main()
