#!/usr/bin/env python3
"""Recomputes the requirements section of a campaign's mc_summary.json from its runs.csv and
the scenario's limits, independently of the C++ code (plain Python: csv, math), and compares.

usage: requirement_stats_check.py CAMPAIGN_DIR SCENARIO_JSON
Prints one line per mismatch and exits 1 if there is any; exits 0 when everything agrees.

The Clopper-Pearson bounds are found here by bisection on the binomial tail sums
(P[X >= k | p] = alpha/2 for the lower bound, P[X <= k | p] = alpha/2 for the upper), not on
the incomplete beta function the engine uses: the two are equal by the beta-binomial identity.
"""
import csv
import json
import math
import sys

ALPHA = 0.05
KINDS = [("min_clearance_m", ".min_surface_m", True),
         ("min_separation_velocity_mps", ".sep_vel_mps", True),
         ("max_tip_off_rate_dps", ".tip_off_dps", False)]


def binom_cdf(k, n, p):
    """P[X <= k] for X ~ Binomial(n, p), summed in log space."""
    if k < 0:
        return 0.0
    if k >= n:
        return 1.0
    if p <= 0.0:
        return 1.0
    if p >= 1.0:
        return 0.0
    lp, lq = math.log(p), math.log1p(-p)
    terms = [math.lgamma(n + 1) - math.lgamma(i + 1) - math.lgamma(n - i + 1) + i * lp + (n - i) * lq
             for i in range(k + 1)]
    m = max(terms)
    return min(1.0, math.exp(m) * sum(math.exp(t - m) for t in terms))


def bisect(f, lo=0.0, hi=1.0):
    """The root of an increasing f on [lo, hi]."""
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(mid) < 0.0:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-15:
            break
    return 0.5 * (lo + hi)


def clopper_pearson(k, n):
    if n == 0:
        return 0.0, 1.0
    lo = 0.0 if k == 0 else bisect(lambda p: (1.0 - binom_cdf(k - 1, n, p)) - ALPHA / 2)
    hi = 1.0 if k == n else bisect(lambda p: ALPHA / 2 - binom_cdf(k, n, p))
    return lo, hi


def quantile(sorted_values, q):
    """Linear interpolation between order statistics (type 7)."""
    h = q * (len(sorted_values) - 1)
    i = int(math.floor(h))
    if i + 1 >= len(sorted_values):
        return sorted_values[-1]
    return sorted_values[i] + (h - i) * (sorted_values[i + 1] - sorted_values[i])


def number(field):
    try:
        v = float(field)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def main():
    cdir, scenario = sys.argv[1], sys.argv[2]
    with open(cdir + "/runs.csv", newline="") as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    limits = json.load(open(scenario)).get("requirements", {})
    summary = json.load(open(cdir + "/mc_summary.json"))["requirements"]
    bad = []

    def close(what, a, b, tol=1e-9):
        if a is None or b is None:
            if a is not b:
                bad.append("%s: %r != %r" % (what, a, b))
        elif abs(a - b) > tol * max(1.0, abs(a), abs(b)):
            bad.append("%s: %r != %r" % (what, a, b))

    def same(what, a, b):
        if a != b:
            bad.append("%s: %r != %r" % (what, a, b))

    evaluated = [r for r in rows if r[2] != "numerical_failure"]
    same("evaluated_runs", summary["evaluated_runs"], len(evaluated))
    items = {i["requirement"]: i for i in summary["items"]}
    failing_any = set()
    for name, suffix, lower_worse in KINDS:
        if name not in limits:
            same(name + " absent", name in items, False)
            continue
        limit = limits[name]
        item = items.get(name)
        if item is None:
            bad.append(name + ": missing from the summary")
            continue
        cols = [(h[:-len(suffix)], c) for c, h in enumerate(header) if h.endswith(suffix)]
        margins, runs_fail, worst = [], 0, []
        per = {t: [] for t, _ in cols}
        for r in evaluated:
            vals = [(number(r[c]), t) for t, c in cols]
            vals = [(v, t) for v, t in vals if v is not None]
            for v, t in vals:
                per[t].append((v - limit) if lower_worse else (limit - v))
            if not vals:
                continue
            v, t = (min if lower_worse else max)(vals, key=lambda x: x[0])
            m = (v - limit) if lower_worse else (limit - v)
            margins.append(m)
            worst.append((m, int(r[0])))
            if m < 0:
                runs_fail += 1
                failing_any.add(r[0])
        same(name + " runs", item["runs"], len(evaluated))
        same(name + " fail", item["fail"], runs_fail)
        lo, hi = clopper_pearson(runs_fail, len(evaluated))
        close(name + " ci95_lo", item["ci95_lo"], lo, 1e-9)
        close(name + " ci95_hi", item["ci95_hi"], hi, 1e-9)
        close(name + " p_fail", item["p_fail"], runs_fail / len(evaluated) if evaluated else 0.0)
        s = sorted(margins)
        if s:
            close(name + " margin min", item["margin"]["min"], s[0])
            close(name + " margin p1", item["margin"]["p1"], quantile(s, 0.01))
            close(name + " margin p50", item["margin"]["p50"], quantile(s, 0.50))
        worst.sort(key=lambda x: x[0])  # stable: the earlier run first on a tie
        same(name + " worst runs", [w["run"] for w in item["worst_runs"]], [w[1] for w in worst[:10]])
        for w in item["worst_runs"]:
            if not w["replay"].endswith("--run %d" % w["run"]):
                bad.append(name + ": replay command " + w["replay"])
        pt = {x["where"]: x for x in item["per_target"]}
        for t, m in per.items():
            if not m:
                continue
            if t not in pt:
                bad.append("%s: no per-target entry for %s" % (name, t))
                continue
            same("%s %s fail" % (name, t), pt[t]["fail"], sum(1 for x in m if x < 0))
            close("%s %s margin min" % (name, t), pt[t]["margin"]["min"], min(m))
    same("any_requirement fail", summary["any_requirement"]["fail"], len(failing_any))
    same("all_met", summary["all_met"], bool(items) and not failing_any and bool(evaluated))
    for b in bad:
        print(b)
    print("%d mismatches over %d runs, %d requirements" % (len(bad), len(rows), len(items)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
