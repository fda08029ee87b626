#!/usr/bin/env python3
"""Reads MAST's CCSDS exports back with a parser written from the standards, not from MAST.

OEM: CCSDS 502.0-B-3 (Orbit Data Messages), KVN; AEM: CCSDS 504.0-B-2 (Attitude Data
Messages), KVN. The parser checks the header and metadata keywords (only those of the
standard's tables, the mandatory ones present, in the tables' order), META_START/META_STOP
and DATA_START/DATA_STOP framing, epochs inside START_TIME..STOP_TIME and strictly increasing,
the units (OEM km and km/s), unit quaternions; then compares every data line with
trajectory.csv: time (epoch - scenario epoch), position, velocity, and the attitude matrix of
the AEM quaternion (CCSDS convention, EME2000 -> body) with the transpose of the body -> ECI
rotation of trajectory.csv's (Hamilton) quaternion.

Usage: ccsds_read_back.py --mast BUILD/mast --source SRC --out DIR   (exit 0 = pass)
"""

import argparse, csv, datetime, json, math, os, subprocess, sys

OEM_HEADER = [("CCSDS_OEM_VERS", True), ("CLASSIFICATION", False), ("CREATION_DATE", True),
              ("ORIGINATOR", True), ("MESSAGE_ID", False)]
OEM_META = [("OBJECT_NAME", True), ("OBJECT_ID", True), ("CENTER_NAME", True), ("REF_FRAME", True),
            ("REF_FRAME_EPOCH", False), ("TIME_SYSTEM", True), ("START_TIME", True),
            ("USEABLE_START_TIME", False), ("USEABLE_STOP_TIME", False), ("STOP_TIME", True),
            ("INTERPOLATION", False), ("INTERPOLATION_DEGREE", False)]
AEM_HEADER = [("CCSDS_AEM_VERS", True), ("CLASSIFICATION", False), ("CREATION_DATE", True),
              ("ORIGINATOR", True), ("MESSAGE_ID", False)]
AEM_META = [("OBJECT_NAME", True), ("OBJECT_ID", True), ("CENTER_NAME", False), ("REF_FRAME_A", True),
            ("REF_FRAME_B", True), ("TIME_SYSTEM", True), ("START_TIME", True),
            ("USEABLE_START_TIME", False), ("USEABLE_STOP_TIME", False), ("STOP_TIME", True),
            ("ATTITUDE_TYPE", True), ("EULER_ROT_SEQ", False), ("ANGVEL_FRAME", False),
            ("INTERPOLATION_METHOD", False), ("INTERPOLATION_DEGREE", False)]


class Bad(Exception):
    pass


def parse_epoch(text):
    # CCSDS ASCII time code A: YYYY-MM-DDThh:mm:ss[.d->d][Z]
    t = text.rstrip("Z")
    date, _, clock = t.partition("T")
    y, mo, d = (int(x) for x in date.split("-"))
    hh, mm, ss = clock.split(":")
    sec = float(ss)
    whole = int(sec)
    return datetime.datetime(y, mo, d, int(hh), int(mm), whole, tzinfo=datetime.timezone.utc), sec - whole


def seconds_between(a, b):
    (da, fa), (db, fb) = a, b
    return (db - da).total_seconds() + (fb - fa)


def keyword_block(lines, i, table, where, stop=None):
    """KEY = value lines of one block in the table's order; COMMENT lines only before the
    first keyword (metadata) or anywhere in the header; returns (values, next index)."""
    names = [k for k, _ in table]
    values, last = {}, -1
    while i < len(lines):
        line = lines[i].strip()
        if not line or line.startswith("COMMENT"):
            if line.startswith("COMMENT") and stop is not None and values:
                raise Bad("%s: COMMENT after the first keyword (line %d)" % (where, i + 1))
            i += 1
            continue
        if stop is not None and line == stop:
            break
        if "=" not in line:
            if stop is None:
                break
            raise Bad("%s: line %d is not KEY = value: %r" % (where, i + 1, line))
        key, _, value = (x.strip() for x in line.partition("="))
        if key not in names:
            if stop is None:
                break
            raise Bad("%s: keyword %s is not in the standard's table (line %d)" % (where, key, i + 1))
        k = names.index(key)
        if k <= last:
            raise Bad("%s: keyword %s out of order or repeated (line %d)" % (where, key, i + 1))
        last = k
        values[key] = value
        i += 1
    for k, mandatory in table:
        if mandatory and k not in values:
            raise Bad("%s: mandatory keyword %s missing" % (where, k))
    return values, i


def skip_blank(lines, i):
    while i < len(lines) and not lines[i].strip():
        i += 1
    return i


def parse_message(path, header_table, meta_table, data_framed, columns):
    lines = open(path).read().split("\n")
    i = skip_blank(lines, 0)
    if not lines[i].startswith(header_table[0][0]):
        raise Bad("%s: the first keyword must be %s" % (path, header_table[0][0]))
    header, i = keyword_block(lines, i, header_table, path + " header")
    segments = []
    while True:
        i = skip_blank(lines, i)
        if i >= len(lines):
            break
        if lines[i].strip() != "META_START":
            raise Bad("%s: line %d: expected META_START, got %r" % (path, i + 1, lines[i]))
        meta, i = keyword_block(lines, i + 1, meta_table, "%s segment %d" % (path, len(segments) + 1), "META_STOP")
        if i >= len(lines):
            raise Bad("%s: META_STOP missing" % path)
        i = skip_blank(lines, i + 1)
        if data_framed:
            if lines[i].strip() != "DATA_START":
                raise Bad("%s: line %d: expected DATA_START" % (path, i + 1))
            i += 1
        rows = []
        while i < len(lines):
            line = lines[i].strip()
            if data_framed and line == "DATA_STOP":
                i += 1
                break
            if not data_framed and (line == "META_START" or line.startswith("COVARIANCE_START")):
                break
            if not line or line.startswith("COMMENT"):
                i += 1
                continue
            f = line.split()
            if len(f) not in columns:
                raise Bad("%s: line %d has %d fields (expected %s)" % (path, i + 1, len(f), columns))
            rows.append((parse_epoch(f[0]), [float(x) for x in f[1:]]))
            i += 1
        else:
            if data_framed:
                raise Bad("%s: DATA_STOP missing" % path)
        start, stop = parse_epoch(meta["START_TIME"]), parse_epoch(meta["STOP_TIME"])
        for k, (e, _) in enumerate(rows):
            if seconds_between(start, e) < -1e-9 or seconds_between(e, stop) < -1e-9:
                raise Bad("%s: %s: an epoch outside START_TIME..STOP_TIME" % (path, meta["OBJECT_NAME"]))
            if k and seconds_between(rows[k - 1][0], e) <= 0:
                raise Bad("%s: %s: epochs do not increase" % (path, meta["OBJECT_NAME"]))
        segments.append((meta, rows))
    return header, segments


def read_trajectory(path):
    tr = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            tr.setdefault(r["body"], {})[float(r["t_s"])] = r  # the last row of a repeated time
    return tr


def hamilton_matrix(w, x, y, z):
    """Rotation of q v q* (body -> ECI for MAST's quat_body_to_eci)."""
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def ccsds_attitude_matrix(q1, q2, q3, qc):
    """The attitude matrix A(q) of a CCSDS quaternion A -> B (vector part q1..q3, scalar qc):
    v_B = A v_A, A = (qc^2 - |q|^2) I + 2 q q^T - 2 qc [q x]."""
    q = [q1, q2, q3]
    s = qc * qc - (q1 * q1 + q2 * q2 + q3 * q3)
    cross = [[0, -q3, q2], [q3, 0, -q1], [-q2, q1, 0]]
    return [[(s if i == j else 0) + 2 * q[i] * q[j] - 2 * qc * cross[i][j] for j in range(3)] for i in range(3)]


def check_run(out, epoch0_text, failures, label):
    tr = read_trajectory(os.path.join(out, "trajectory.csv"))
    epoch0 = parse_epoch(epoch0_text)
    worst = {"t_s": 0.0, "pos_km": 0.0, "vel_kmps": 0.0, "dcm": 0.0, "norm": 0.0}

    def fail(msg):
        failures.append("%s: %s" % (label, msg))

    oh, oem = parse_message(os.path.join(out, "trajectory.oem"), OEM_HEADER, OEM_META, False, (7, 10))
    if oh["CCSDS_OEM_VERS"] != "3.0":
        fail("CCSDS_OEM_VERS %s" % oh["CCSDS_OEM_VERS"])
    ah, aem = parse_message(os.path.join(out, "attitude.aem"), AEM_HEADER, AEM_META, True, (5,))
    if ah["CCSDS_AEM_VERS"] != "2.0":
        fail("CCSDS_AEM_VERS %s" % ah["CCSDS_AEM_VERS"])
    for name, segs in (("OEM", oem), ("AEM", aem)):
        if sorted(m["OBJECT_NAME"] for m, _ in segs) != sorted(tr):
            fail("%s segments %s, trajectory bodies %s" % (name, [m["OBJECT_NAME"] for m, _ in segs], sorted(tr)))
    for meta, rows in oem:
        body = tr.get(meta["OBJECT_NAME"], {})
        if (meta["CENTER_NAME"], meta["REF_FRAME"], meta["TIME_SYSTEM"]) != ("EARTH", "EME2000", "UTC"):
            fail("OEM %s: centre/frame/time %s" % (meta["OBJECT_NAME"], meta))
        if len(rows) != len(body):
            fail("OEM %s: %d lines for %d sample times" % (meta["OBJECT_NAME"], len(rows), len(body)))
        times = sorted(body)
        for (e, v), t in zip(rows, times):
            r = body[t]
            worst["t_s"] = max(worst["t_s"], abs(seconds_between(epoch0, e) - t))
            for k, c in enumerate("xyz"):
                worst["pos_km"] = max(worst["pos_km"], abs(v[k] - float(r["pos_eci_%s_m" % c]) / 1000.0))
                worst["vel_kmps"] = max(worst["vel_kmps"], abs(v[3 + k] - float(r["vel_eci_%s_mps" % c]) / 1000.0))
    for meta, rows in aem:
        body = tr.get(meta["OBJECT_NAME"], {})
        if (meta["REF_FRAME_A"], meta["ATTITUDE_TYPE"], meta["TIME_SYSTEM"]) != ("EME2000", "QUATERNION", "UTC"):
            fail("AEM %s: frames/type/time %s" % (meta["OBJECT_NAME"], meta))
        if len(rows) != len(body):
            fail("AEM %s: %d lines for %d sample times" % (meta["OBJECT_NAME"], len(rows), len(body)))
        for (e, q), t in zip(rows, sorted(body)):
            r = body[t]
            worst["t_s"] = max(worst["t_s"], abs(seconds_between(epoch0, e) - t))
            worst["norm"] = max(worst["norm"], abs(math.sqrt(sum(x * x for x in q)) - 1.0))
            qw = [float(r["quat_body_to_eci_" + c]) for c in "wxyz"]
            n = math.sqrt(sum(x * x for x in qw))
            b2e = hamilton_matrix(*(x / n for x in qw))
            a = ccsds_attitude_matrix(*q)
            for i in range(3):
                for j in range(3):
                    worst["dcm"] = max(worst["dcm"], abs(a[i][j] - b2e[j][i]))  # EME2000 -> body = b2e^T
    # OEM prints km to 1e-9 (1 um), trajectory.csv m to 1e-6: both round at 0.5 um
    limits = {"t_s": 1e-6, "pos_km": 1.1e-9, "vel_kmps": 1.1e-12, "dcm": 1e-9, "norm": 1e-10}
    for k, lim in limits.items():
        if not worst[k] <= lim:
            fail("largest %s difference %.3g > %.3g" % (k, worst[k], lim))
    first = min(parse_epoch(m["START_TIME"])[0] for m, _ in oem)
    print("%s: %d OEM and %d AEM segments, %d lines; first epoch %s; worst %s" % (
        label, len(oem), len(aem), sum(len(r) for _, r in oem), first.isoformat(),
        ", ".join("%s %.2g" % kv for kv in worst.items())))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mast", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    failures = []
    with open(os.path.join(a.source, "scenarios", "single_separation.json")) as f:
        sc = json.load(f)
    # a scenario with an epoch, sampled every second (the stage spins: the attitude changes)
    sc["epoch_utc"] = "2026-06-21T12:00:00.25Z"
    sc["simulation"]["output_dt_s"] = 1.0
    path = os.path.join(a.out, "with_epoch.json")
    with open(path, "w") as f:
        json.dump(sc, f)
    run_dir = os.path.join(a.out, "with_epoch")
    r = subprocess.run([a.mast, "run", path, "--out", run_dir, "--ccsds", "--quiet", "--force"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        print("mast run --ccsds failed: " + r.stderr)
        return 1
    check_run(run_dir, "2026-06-21T12:00:00.25", failures, "run --ccsds, epoch 2026-06-21T12:00:00.25Z")
    # mast export of the same directory writes the same messages (but the creation date)
    keep = {n: open(os.path.join(run_dir, n)).read() for n in ("trajectory.oem", "attitude.aem")}
    r = subprocess.run([a.mast, "export", run_dir, "--oem", "--aem", "--scenario", path, "--quiet"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        failures.append("mast export failed: " + r.stderr)
    strip = lambda s: [l for l in s.splitlines() if not l.startswith("CREATION_DATE")]
    for n, text in keep.items():
        if strip(open(os.path.join(run_dir, n)).read()) != strip(text):
            failures.append("mast export wrote a different %s than mast run --ccsds" % n)
    # and without --scenario: the epoch from summary.json's epoch_utc
    with open(os.path.join(run_dir, "summary.json")) as f:
        if json.load(f).get("epoch_utc") != "2026-06-21T12:00:00.25Z":
            failures.append("summary.json does not hold the scenario's epoch_utc")
    for n in keep:
        os.remove(os.path.join(run_dir, n))
    r = subprocess.run([a.mast, "export", run_dir, "--quiet"], capture_output=True, text=True)
    if r.returncode != 0:
        failures.append("mast export without --scenario failed: " + r.stderr)
    for n, text in keep.items():
        p = os.path.join(run_dir, n)
        if not os.path.exists(p) or strip(open(p).read()) != strip(text):
            failures.append("mast export without --scenario wrote a different %s" % n)
    # without /epoch_utc: J2000 (TT) in UTC by the loader's TT - UTC of 69.184 s
    del sc["epoch_utc"]
    path = os.path.join(a.out, "no_epoch.json")
    with open(path, "w") as f:
        json.dump(sc, f)
    run_dir = os.path.join(a.out, "no_epoch")
    r = subprocess.run([a.mast, "run", path, "--out", run_dir, "--quiet", "--force"], capture_output=True, text=True)
    r2 = subprocess.run([a.mast, "export", run_dir, "--scenario", path, "--quiet"], capture_output=True, text=True)
    if r.returncode or r2.returncode:
        failures.append("run/export without an epoch failed: " + r.stderr + r2.stderr)
    else:
        check_run(run_dir, "2000-01-01T11:58:50.816", failures, "export, no epoch (J2000 TT)")
    # summary.json says null: export without --scenario takes J2000 too
    with open(os.path.join(run_dir, "summary.json")) as f:
        if "epoch_utc" not in json.load(f) or json.load(open(os.path.join(run_dir, "summary.json")))["epoch_utc"] is not None:
            failures.append("summary.json of a run without /epoch_utc: epoch_utc is not null")
    r3 = subprocess.run([a.mast, "export", run_dir, "--quiet"], capture_output=True, text=True)
    if r3.returncode:
        failures.append("export without an epoch and without --scenario failed: " + r3.stderr)
    else:
        check_run(run_dir, "2000-01-01T11:58:50.816", failures, "export from summary.json, no epoch (J2000 TT)")
    # a directory without trajectory.csv is refused with a message
    r = subprocess.run([a.mast, "export", a.out], capture_output=True, text=True)
    if r.returncode != 2 or "trajectory.csv" not in r.stderr:
        failures.append("mast export of a non-run directory: exit %d, %r" % (r.returncode, r.stderr))
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except Bad as e:
        print("FAIL " + str(e))
        sys.exit(1)
