#!/usr/bin/env python3
"""Browser test of the visual report (make test-browser; docs/report.md).

For the reference scenario (vega_ssms) and the collision case it runs `mast run --report`,
opens report.html from file:// in headless Chromium with the page's self-test (#selftest),
and checks the verdict the page writes into #selftest-verdict: no console errors, the 3D
canvas is not blank (pixel count), moving the timeline moves bodies (positions and pixels),
every camera preset draws, the plots have data. A small Monte Carlo campaign's report is
checked the same way (charts and errors). Screenshots go to OUT/*.png. Python 3 stdlib only.
Exit status 0 when every check passes.
"""

import argparse
import html.parser
import json
import os
import subprocess
import sys

CHROMIUM_FLAGS = [
    "--headless=new", "--no-sandbox", "--disable-gpu", "--use-gl=angle", "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader", "--hide-scrollbars", "--mute-audio", "--no-first-run",
    "--disable-extensions", "--enable-logging=stderr", "--v=0",
]
MAX_REPORT_BYTES = 10_000_000


class VerdictParser(html.parser.HTMLParser):
    """Collects the text of <pre id="selftest-verdict">."""

    def __init__(self):
        super().__init__()
        self.inside = False
        self.text = None

    def handle_starttag(self, tag, attrs):
        if tag == "pre" and ("id", "selftest-verdict") in attrs:
            self.inside = True
            self.text = ""

    def handle_endtag(self, tag):
        if tag == "pre":
            self.inside = False

    def handle_data(self, data):
        if self.inside:
            self.text += data


def chromium(browser, url, extra, timeout_s=180):
    cmd = [browser] + CHROMIUM_FLAGS + extra + [url]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s)


def page_errors(stderr):
    """Uncaught exceptions and console errors that Chromium logged from the page."""
    bad = []
    for line in stderr.splitlines():
        if "CONSOLE" in line and ("Uncaught" in line or "Error" in line):
            bad.append(line.strip())
    return bad


def selftest(browser, report, window):
    url = "file://" + os.path.abspath(report) + "#selftest"
    r = chromium(browser, url, ["--window-size=" + window, "--virtual-time-budget=20000", "--dump-dom"])
    p = VerdictParser()
    p.feed(r.stdout)
    if not p.text:
        return None, page_errors(r.stderr), r.stderr[-2000:]
    return json.loads(p.text), page_errors(r.stderr), ""


def screenshot(browser, report, fragment, png, window):
    url = "file://" + os.path.abspath(report) + "#" + fragment
    r = chromium(browser, url, ["--window-size=" + window, "--virtual-time-budget=8000",
                                "--screenshot=" + os.path.abspath(png)])
    ok = os.path.exists(png) and os.path.getsize(png) > 10_000
    return ok, page_errors(r.stderr)


def view_fragment(run_dir):
    """The moment to show: the first collision (following one of the two bodies), else the
    closest approach of the first flagged pair (a fly-by), else of the closest pair."""
    with open(os.path.join(run_dir, "summary.json")) as f:
        s = json.load(f)
    for e in s.get("events", []):
        if e["event"] == "collision":
            return "t=%.6f&follow=%s&zoom=flag" % (e["t_s"], e["body"])
    pairs = s.get("pairs", [])
    flagged = [p for p in pairs if p.get("flags")]
    pool = flagged or pairs
    if not pool:
        return "t=%.3f&fit" % s.get("simulated_time_s", 0.0)
    p = min(pool, key=lambda p: p["min_surface_distance_m"])
    return "t=%.3f&pair=%s/%s&zoom=min" % (p["t_min_surface_distance_s"] + 0.5, p["body_a"], p["body_b"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mast", required=True, help="the mast binary")
    ap.add_argument("--source", default=".", help="the source tree (scenarios/)")
    ap.add_argument("--out", required=True, help="output directory (runs, reports, screenshots)")
    ap.add_argument("--browser", default="/usr/bin/chromium")
    args = ap.parse_args()
    if not os.path.exists(args.browser):
        print("test-browser: %s is missing (Debian package chromium)" % args.browser, file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    failures = []
    summary = []

    def check(cond, what):
        print(("  ok    " if cond else "  FAIL  ") + what)
        if not cond:
            failures.append(what)

    cases = [("vega_ssms", "run"), ("collision_case", "run"), ("mc_collision_case", "mc")]
    for name, kind in cases:
        out = os.path.join(args.out, name)
        if kind == "run":
            cmd = [args.mast, "run", os.path.join(args.source, "scenarios", name + ".json"), "--out", out,
                   "--report", "--quiet", "--force"]
        else:
            cmd = [args.mast, "mc", os.path.join(args.source, "scenarios", "collision_case.json"), "--runs", "3",
                   "--seed", "7", "--threads", "2", "--out", out, "--quiet", "--force"]
        print("%s: %s" % (name, " ".join(cmd)))
        r = subprocess.run(cmd, capture_output=True, text=True)
        check(r.returncode == 0, "%s: %s exits 0 (got %d: %s)" % (name, cmd[1], r.returncode, r.stderr.strip()[-300:]))
        if kind == "mc":
            r = subprocess.run([args.mast, "report", out, "--quiet"], capture_output=True, text=True)
            check(r.returncode == 0, "%s: mast report exits 0 (%s)" % (name, r.stderr.strip()))
        report = os.path.join(out, "report.html")
        if not os.path.exists(report):
            check(False, "%s: %s written" % (name, report))
            continue
        size = os.path.getsize(report)
        check(size <= MAX_REPORT_BYTES, "%s: report.html is %d bytes (at most %d)" % (name, size, MAX_REPORT_BYTES))
        verdict, errors, tail = selftest(args.browser, report, "1400,900")
        if verdict is None:
            check(False, "%s: the page wrote a self-test verdict (chromium stderr: %s)" % (name, tail))
            continue
        check(not verdict["errors"], "%s: no page or console errors %s" % (name, verdict["errors"]))
        check(not errors, "%s: chromium logged no console errors %s" % (name, errors))
        for k, c in sorted(verdict["checks"].items()):
            detail = {x: y for x, y in c.items() if x != "ok"}
            check(bool(c["ok"]), "%s: %s %s" % (name, k, json.dumps(detail)))
        shots = []
        if kind == "run":
            frag = view_fragment(out)
            shots = [(frag, name + ".png", "1400,900"), (frag, name + "_page.png", "1400,2600")]
        else:
            shots = [("", name + ".png", "1400,1300")]
        for frag, png, window in shots:
            path = os.path.join(args.out, png)
            if os.path.exists(path):
                os.remove(path)
            ok, errs = screenshot(args.browser, report, frag, path, window)
            check(ok and not errs, "%s: screenshot %s (#%s) %s" % (name, path, frag, errs or ""))
        summary.append({"case": name, "report": report, "bytes": size, "checks": verdict["checks"],
                        "screenshots": [os.path.join(args.out, s[1]) for s in shots]})
    with open(os.path.join(args.out, "browser_results.json"), "w") as f:
        json.dump({"ok": not failures, "failures": failures, "cases": summary}, f, indent=1)
    print("test-browser: %d failure(s); results in %s" % (len(failures), os.path.join(args.out, "browser_results.json")))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
