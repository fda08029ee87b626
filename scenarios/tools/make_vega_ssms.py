#!/usr/bin/env python3
"""Writes scenarios/vega_ssms.json and scenarios/collision_case.json.

The paper (Gaessler et al., ICATT 2021, section 5, Tables 4-5) gives the orbit, the initial
rate, the module layout and the separation sequence of its hypothetical VEGA SSMS test case,
but no masses, inertias, geometry or spring data. Every such number below is a plausible,
hypothetical value chosen here; the script documents the choices. Run it from anywhere:
    python3 scenarios/tools/make_vega_ssms.py
"""
import copy
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.dirname(HERE)


def box_moi(m, a, b, c):
    return [m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12]


def box(size, pos=(0, 0, 0)):
    return {"type": "box", "size_m": list(size), "pos_m": list(pos)}


# --- upper stage: AVUM-class core + SSMS modules (paper Fig. 6); body z = long axis, up ---
core = {
    "name": "upper_stage",
    "mass_kg": 750.0,
    "cog_body_m": [0, 0, -0.9],
    "moi_kgm2": [368.0, 368.0, 375.0],
    "cd": 2.2,
    "drag_area_m2": 3.1,
    "longitudinal_axis_body": [0, 0, 1],
    "shapes": [{"type": "cylinder", "radius_m": 1.0, "height_m": 1.7, "pos_m": [0, 0, -0.85]}],
}

hex_apothem = math.cos(math.pi / 6)  # circumradius 1 m
hex_faces = []
for k in range(6):
    a = math.radians(30 + 60 * k)
    hex_faces.append({"name": "face_%d" % k,
                      "pos_m": [round(hex_apothem * math.cos(a), 6), round(hex_apothem * math.sin(a), 6), 0.0],
                      "normal": [round(math.cos(a), 9), round(math.sin(a), 9), 0.0],
                      "interface_radius_m": 0.3})

modules = [
    {"name": "adapter", "kind": "adapter", "mass_kg": 45.0, "moi_kgm2": [25.0, 25.0, 40.0],
     "placement": {"pos_us_m": [0, 0, 0.15]},
     "shapes": [{"type": "cone_frustum", "radius_bottom_m": 1.0, "radius_top_m": 0.9, "height_m": 0.3}]},
    {"name": "hex", "kind": "hex", "mass_kg": 130.0, "moi_kgm2": [63.0, 63.0, 113.0],
     "placement": {"pos_us_m": [0, 0, 0.7]},
     "shapes": [{"type": "hex_prism", "radius_m": 1.0, "height_m": 0.8}],
     "attachment_points": hex_faces},
    {"name": "plate", "kind": "plate", "mass_kg": 55.0, "moi_kgm2": [16.7, 16.7, 33.3],
     "placement": {"pos_us_m": [0, 0, 1.13]},
     "shapes": [{"type": "cylinder", "radius_m": 1.1, "height_m": 0.06}],
     "attachment_points": [
         {"name": "micro_%d" % k,
          "pos_m": [round(0.85 * math.cos(math.radians(45 + 90 * k)), 6),
                    round(0.85 * math.sin(math.radians(45 + 90 * k)), 6), 0.03],
          "normal": [0, 0, 1], "interface_radius_m": 0.25} for k in range(4)]},
    {"name": "column", "kind": "column", "mass_kg": 45.0, "moi_kgm2": [11.0, 11.0, 4.1],
     "placement": {"pos_us_m": [0, 0, 1.96]},
     "shapes": [{"type": "cylinder", "radius_m": 0.3, "height_m": 1.6}],
     "attachment_points": [{"name": "top", "pos_m": [0, 0, 0.8], "normal": [0, 0, 1],
                            "interface_radius_m": 0.28}]},
]
for k in range(4):
    a = math.radians(90 * k)
    modules.append(
        {"name": "tower_%d" % k, "kind": "tower", "mass_kg": 8.0, "moi_kgm2": box_moi(8.0, 0.12, 0.12, 1.0),
         "placement": {"pos_us_m": [round(0.55 * math.cos(a), 6), round(0.55 * math.sin(a), 6), 1.66]},
         "shapes": [box((0.12, 0.12, 1.0))],
         "attachment_points": [{"name": "top", "pos_m": [0, 0, 0.5], "normal": [0, 0, 1],
                                "interface_radius_m": 0.06}]})
core["modules"] = modules
core["initial"] = {
    "orbit": {"altitude_m": 800000, "eccentricity": 0, "inclination_deg": 98.696, "raan_deg": 0,
              "arg_latitude_deg": 0},
    "attitude": {"frame": "lvlh", "quat_body_to_frame_wxyz": [1, 0, 0, 0]},
    "rate_body_dps": [5, 0.1, 0.2],
}


# --- CubeSat dispensers on HEX faces 0, 2, 4: hollow tubes (5 mm walls), frame z = outward ---
def dispenser(name, n_slots):
    width, height, depth, wall = 0.38, 0.16, 0.42, 0.01
    pitch = 0.115
    slots = [[round((k - (n_slots - 1) / 2) * pitch, 6), 0, 0.011] for k in range(n_slots)]
    return {
        "name": name, "mass_kg": 12.0, "cog_body_m": [0, 0, 0.2], "moi_kgm2": [0.3, 0.4, 0.3],
        "rail_axis": [0, 0, 1], "rail_length_m": 0.41, "slots_m": slots,
        "shapes": [box((width, wall, depth), (0, -height / 2 + wall / 2, depth / 2)),
                   box((width, wall, depth), (0, height / 2 - wall / 2, depth / 2)),
                   box((wall, height - 2 * wall, depth), (-width / 2 + wall / 2, 0, depth / 2)),
                   box((wall, height - 2 * wall, depth), (width / 2 - wall / 2, 0, depth / 2)),
                   box((width, height, wall), (0, 0, wall / 2))],
    }


dispensers = [dispenser("dispenser_a", 3), dispenser("dispenser_b", 3), dispenser("dispenser_c", 2)]


# --- payloads (Table 5); body origin at the interface (bottom/rear face centre), z outward ---
def cosine(f_max, k, pos=None):
    a = {"model": "cosine", "f_max_n": f_max, "k_npm": k}
    if pos is not None:
        a["pos_us_m"] = pos
    return a


payloads = []
payloads.append({
    "name": "mini_sat", "mass_kg": 300.0, "cog_body_m": [0, 0, 0.5], "moi_kgm2": [50.0, 50.0, 50.0],
    "cd": 2.2, "drag_area_m2": 1.0, "shapes": [box((1.0, 1.0, 1.0), (0, 0, 0.5))],
    "separation": {"type": "longitudinal", "t_act_s": 0.01,
                   "actuators": [cosine(600.0, 30000.0, [x, y, 2.76]) for x, y in
                                 [(0.2, 0), (-0.2, 0), (0, 0.2), (0, -0.2)]]}})
for k in range(4):
    payloads.append({
        "name": "nano_tower_%d" % k, "mass_kg": 5.0, "cog_body_m": [0, 0, 0.15],
        "moi_kgm2": box_moi(5.0, 0.2, 0.2, 0.3), "cd": 2.2, "drag_area_m2": 0.04,
        "shapes": [box((0.2, 0.2, 0.3), (0, 0, 0.15))],
        "separation": {"type": "longitudinal", "actuators": [cosine(50.0, 2000.0)]}})
for k in range(4):
    a = math.radians(45 + 90 * k)
    c = (0.85 * math.cos(a), 0.85 * math.sin(a))
    payloads.append({
        "name": "micro_%d" % k, "mass_kg": 60.0, "cog_body_m": [0, 0, 0.225],
        "moi_kgm2": box_moi(60.0, 0.45, 0.45, 0.45), "cd": 2.2, "drag_area_m2": 0.2,
        "shapes": [box((0.45, 0.45, 0.45), (0, 0, 0.225))],
        "separation": {"type": "longitudinal", "actuators": [
            {"model": "stroke", "f_k_n": 150.0, "k_npm": 1000.0, "stroke_m": 0.06,
             "pos_us_m": [round(c[0] + 0.15 * math.cos(a + math.pi / 2), 6),
                          round(c[1] + 0.15 * math.sin(a + math.pi / 2), 6), 1.16]},
            {"model": "stroke", "f_k_n": 150.0, "k_npm": 1000.0, "stroke_m": 0.06,
             "pos_us_m": [round(c[0] - 0.15 * math.cos(a + math.pi / 2), 6),
                          round(c[1] - 0.15 * math.sin(a + math.pi / 2), 6), 1.16]}]}})
for k in range(3):
    payloads.append({
        "name": "nano_hex_%d" % k, "mass_kg": 6.0, "cog_body_m": [0, 0, 0.15],
        "moi_kgm2": box_moi(6.0, 0.2, 0.2, 0.3), "cd": 2.2, "drag_area_m2": 0.04,
        "shapes": [box((0.2, 0.2, 0.3), (0, 0, 0.15))],
        "separation": {"type": "lateral", "actuators": [cosine(60.0, 2000.0)]}})
cubesat_slots = [("dispenser_a", 0), ("dispenser_a", 1), ("dispenser_a", 2), ("dispenser_b", 0),
                 ("dispenser_b", 1), ("dispenser_b", 2), ("dispenser_c", 0), ("dispenser_c", 1)]
for k, (d, s) in enumerate(cubesat_slots):
    payloads.append({
        "name": "cubesat_%d" % (k + 1), "mass_kg": 4.0, "cog_body_m": [0, 0, 0.17],
        "moi_kgm2": box_moi(4.0, 0.1, 0.1, 0.34), "cd": 2.2, "drag_area_m2": 0.01,
        "shapes": [box((0.1, 0.1, 0.34), (0, 0, 0.17))],
        "dispenser": {"name": d, "slot": s},
        "separation": {"type": "lateral", "actuators": [
            {"model": "stroke", "f_k_n": 40.0, "k_npm": 100.0, "stroke_m": 0.1}]}})

routing = {
    "payloads": [{"payload": "mini_sat", "module": "column", "point": "top"}] +
                [{"payload": "nano_tower_%d" % k, "module": "tower_%d" % k, "point": "top"} for k in range(4)] +
                [{"payload": "micro_%d" % k, "module": "plate", "point": "micro_%d" % k} for k in range(4)] +
                [{"payload": "nano_hex_%d" % k, "module": "hex", "point": "face_%d" % (2 * k + 1)} for k in range(3)],
    "dispensers": [{"dispenser": "dispenser_%s" % c, "module": "hex", "point": "face_%d" % (2 * k)}
                   for k, c in enumerate("abc")],
}

cubesat_times = [round(4700 + 750.0 * k / 7) for k in range(8)]
sequences = [
    {"name": "mini", "kind": "simultaneous", "payloads": ["mini_sat"], "t_sep_s": 1300},
    {"name": "towers", "kind": "sequential", "payloads": ["nano_tower_%d" % k for k in range(4)],
     "t_sep_s": [2700, 2750, 2800, 2850]},
    {"name": "plate", "kind": "sequential", "payloads": ["micro_%d" % k for k in range(4)],
     "t_sep_s": [3500, 3550, 3600, 3650]},
    {"name": "hex_lateral", "kind": "simultaneous", "payloads": ["nano_hex_%d" % k for k in range(3)],
     "t_sep_s": 4500},
    {"name": "cubesats", "kind": "sequential", "payloads": ["cubesat_%d" % (k + 1) for k in range(8)],
     "t_sep_s": cubesat_times},
]

# --- AOCS (paper section 5.1, Fig. 16), in its own file as in the paper -------------------
# initial coast; detumbling; LVLH hold; a delta-v manoeuvre after the first separation; after
# each lateral separation from an upper-stage module (the HEX nano-satellites, and each
# dispenser once it is empty) an avoidance manoeuvre: a further 60 deg about the LVLH y axis,
# then a short boost of the main engine
def about_y(deg):
    h = math.radians(deg) / 2
    return [round(math.cos(h), 12), 0.0, round(math.sin(h), 12), 0.0]


attitude = [{"t_s": 0, "mode": "coast"},
            {"t_s": 100, "mode": "detumble"},
            {"t_s": 600, "mode": "lvlh_hold", "quat_body_to_lvlh_wxyz": [1, 0, 0, 0]}]
orbit = [{"t_s": 1400, "mode": "delta_v", "dv_mps": [1.0, 0.0, 0.0], "frame": "lvlh"}]
lateral_done = [4500, cubesat_times[2], cubesat_times[5], cubesat_times[7]]
for k, t in enumerate(lateral_done):
    attitude.append({"t_s": t + 20, "mode": "lvlh_hold", "quat_body_to_lvlh_wxyz": about_y(60 * (k + 1))})
    orbit.append({"t_s": t + 75, "mode": "boost", "duration_s": 1.0})
aocs = {
    "controller": {"natural_frequency_radps": 0.05, "damping_ratio": 0.9, "rate_time_constant_s": 60,
                   "torque_limit_nm": [60, 60, 60]},
    "engine": {"thrust_n": 2450, "axis_body": [0, 0, 1]},
    "attitude": attitude,
    "orbit": orbit,
}
with open(os.path.join(OUT, "vega_ssms_aocs.json"), "w") as f:
    json.dump(aocs, f, indent=2)
    f.write("\n")

vega = {
    "schema_version": 1,
    "name": "vega_ssms",
    "description": (
        "The paper's section 5 test case, a hypothetical VEGA SSMS flight (Tables 4-5): 800 km "
        "circular sun-synchronous orbit, i = 98.696 deg, initial body rate [5, 0.1, 0.2] deg/s; "
        "upper stage = AVUM-class core + adapter + HEX + plate + central column + 4 towers; "
        "1 mini-satellite on the column (longitudinal, 1300 s), 4 nano-satellites on the towers "
        "(longitudinal, 2700-2850 s), 4 micro-satellites on the plate (longitudinal, 3500-3650 s), "
        "3 nano-satellites on HEX faces (lateral, simultaneous, 4500 s), 3 CubeSat dispensers on HEX "
        "faces with 8 CubeSats (lateral, sequential, 4700-5450 s). All masses, inertias, geometry "
        "and spring data are HYPOTHETICAL (the paper gives none); see scenarios/tools/"
        "make_vega_ssms.py. The AOCS timeline (paper Fig. 16) is in vega_ssms_aocs.json."),
    "simulation": {"t_end_s": 6000, "output_dt_s": 10,
                   "step": {"coast_dt_s": 1.0, "separation_dt_s": 0.001, "pre_separation_window_s": 1.0},
                   # drag on, with NRLMSISE-00 (the paper's atmosphere is its predecessor MSIS-86)
                   # at moderate activity (F10.7 = 150 sfu, Ap = 4), epoch J2000 (no epoch_utc)
                   "environment": {"gravity_model": "j3", "drag": True,
                                   "atmosphere": {"model": "nrlmsise00", "f107_sfu": 150,
                                                  "f107_avg_sfu": 150, "ap_daily": 4}}},
    "upper_stage": core,
    "dispensers": dispensers,
    "payloads": payloads,
    "routing": routing,
    "separation_sequences": sequences,
    "aocs": {"file": "vega_ssms_aocs.json"},
    # requirements checked at the end of every run (HYPOTHETICAL limits: the paper states none).
    # The CubeSats leave their rails 15 mm from the dispenser walls, hence 10 mm of clearance.
    "requirements": {"min_clearance_m": 0.01, "min_separation_velocity_mps": 0.3,
                     "max_tip_off_rate_dps": 5.0},
    # Monte Carlo dispersions over the paper's Table 3 parameters (mast mc; mast run runs the
    # nominal scenario). The sigmas are HYPOTHETICAL: 2 % mass, 5 % MoI, 10 ms t_sep, 2 ms
    # t_act, 1 % spring force (springs delivered in matched sets, within +-3 %: with 5 %, the
    # micro-satellites' two springs 0.3 m apart tipped them off beyond 5 deg/s in half the runs),
    # 2 % stroke, all truncated at 3 sigma; the CoG by class, as a mass
    # properties budget of that class would give it: 5 mm for the upper stage and the 300 kg
    # mini-satellite, 1 mm for the 60 kg micro-satellites, 0.5 mm for the 4-6 kg nano-
    # satellites and CubeSats. (A 5 mm CoG sigma on a 5 kg nano-satellite, as one sigma for
    # every body gave, tips it off at ~18 deg/s on average under its 4 springs against the
    # 5 deg/s requirement: every run of a campaign failed. Tip-off grows with the CoG offset
    # over the spring radius, so the small bodies need the tight budget they have in practice.)
    "dispersions": [
        {"target": "*", "parameter": "mass_kg", "sigma": 0.02, "relative": True, "truncate_sigma": 3},
        {"target": "*", "parameter": "moi_kgm2", "sigma": 0.05, "relative": True, "truncate_sigma": 3},
        {"target": "upper_stage", "parameter": "cog_body_m", "sigma": 0.005, "truncate_sigma": 3},
        {"target": "mini_sat", "parameter": "cog_body_m", "sigma": 0.005, "truncate_sigma": 3},
        {"target": "micro_*", "parameter": "cog_body_m", "sigma": 0.001, "truncate_sigma": 3},
        {"target": "nano_*", "parameter": "cog_body_m", "sigma": 0.0005, "truncate_sigma": 3},
        {"target": "cubesat_*", "parameter": "cog_body_m", "sigma": 0.0005, "truncate_sigma": 3},
        {"target": "*", "parameter": "t_sep_s", "sigma": 0.01, "truncate_sigma": 3},
        {"target": "*", "parameter": "t_act_s", "sigma": 0.002, "truncate_sigma": 3},
        {"target": "*", "parameter": "f_max_n", "sigma": 0.01, "relative": True, "truncate_sigma": 3},
        {"target": "*", "parameter": "f_k_n", "sigma": 0.01, "relative": True, "truncate_sigma": 3},
        {"target": "*", "parameter": "stroke_m", "sigma": 0.02, "relative": True, "truncate_sigma": 3},
    ],
}

with open(os.path.join(OUT, "vega_ssms.json"), "w") as f:
    json.dump(vega, f, indent=2)
    f.write("\n")

# --- three days after the separations: the re-approaches of the medium term ----------------
days3 = copy.deepcopy(vega)
days3["name"] = "vega_ssms_3days"
days3["description"] = (
    "vega_ssms run for three days (259,200 s, about 43 orbits) to see the medium-term "
    "re-approaches of the payloads, orbit after orbit (summary.json: pairs[].reapproaches), with "
    "drag (NRLMSISE-00, moderate activity) separating them by their ballistic coefficients. "
    "Trajectory sampled every 60 s. All masses, inertias, geometry and spring data are "
    "HYPOTHETICAL; see vega_ssms.")
days3["simulation"]["t_end_s"] = 259200
days3["simulation"]["output_dt_s"] = 60
days3["aocs"] = {"file": "vega_ssms_aocs.json"}
with open(os.path.join(OUT, "vega_ssms_3days.json"), "w") as f:
    json.dump(days3, f, indent=2)
    f.write("\n")

# --- collision case (paper section 5.3): the mini-satellite and micro_0 collide ------------
col = copy.deepcopy(vega)
col["name"] = "collision_case"
col["description"] = (
    "Paper section 5.3: the vega_ssms scenario with the separation times and springs of the "
    "mini-satellite and micro_0 changed so that they collide: the mini-satellite leaves the "
    "column at 1300 s on weak springs (0.16 m/s), micro_0 leaves the plate at 1338 s on strong "
    "ones (0.59 m/s) and catches it up about 55 s after the first separation. The upper stage "
    "starts without body rate (in the paper the AOCS has detumbled it by then). "
    "All masses, inertias, geometry and spring data are HYPOTHETICAL.")
col["simulation"]["output_dt_s"] = 1
col["upper_stage"]["initial"]["rate_body_dps"] = [0, 0, 0]
mini = next(p for p in col["payloads"] if p["name"] == "mini_sat")
for a in mini["separation"]["actuators"]:
    a["f_max_n"] = 100.0
micro0 = next(p for p in col["payloads"] if p["name"] == "micro_0")
for a in micro0["separation"]["actuators"]:
    a.update({"f_k_n": 100.0, "k_npm": 500.0, "stroke_m": 0.06})
micro0["separation"]["t_sep_s"] = 1338
plate = next(s for s in col["separation_sequences"] if s["name"] == "plate")
plate["payloads"] = ["micro_1", "micro_2", "micro_3"]
plate["t_sep_s"] = [3550, 3600, 3650]
with open(os.path.join(OUT, "collision_case.json"), "w") as f:
    json.dump(col, f, indent=2)
    f.write("\n")
print("wrote vega_ssms.json, vega_ssms_aocs.json, vega_ssms_3days.json and collision_case.json")
