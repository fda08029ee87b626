#!/usr/bin/env python3
"""mast mc's progress on a terminal and off it (cli/progress.cpp).

On a pseudo-terminal (stderr a pty) the bar is drawn: "[###...]", runs/s, elapsed, ETA,
collisions, requirement failures, worst clearance, and it reaches 100 %. With stderr a pipe,
nothing of the bar is written. A campaign whose runs.csv was cut to 3 of 6 rows and resumed
says "resuming from 3 of 6 runs" (on a pipe too).

Usage: progress_pty.py MAST SCENARIO OUTDIR   (exit 0 = pass)
"""
import csv, fcntl, os, pty, re, shutil, struct, subprocess, sys, termios

def run_on_pty(cmd, columns):
    pid, fd = pty.fork()
    if pid == 0:
        fcntl.ioctl(2, termios.TIOCSWINSZ, struct.pack("HHHH", 40, columns, 0, 0))
        # the child: stdout to /dev/null, stderr stays the pty
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.execv(cmd[0], cmd)
    out = b""
    while True:
        try:
            chunk = os.read(fd, 65536)
        except OSError:
            break
        if not chunk:
            break
        out += chunk
    _, status = os.waitpid(pid, 0)
    return os.waitstatus_to_exitcode(status), out.decode(errors="replace")

def main():
    mast, scenario, out = sys.argv[1:4]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    failures = []
    base = [mast, "mc", scenario, "--runs", "6", "--seed", "3", "--threads", "1", "--force"]
    for columns, words in ((160, ("[", "#", "runs/s", "elapsed", "ETA", "collisions", "req. failures",
                                  "worst clearance", "6/6", "100%")),
                           (80, ("[", "#", "6/6", "/s", "ETA", "coll", "req", "worst"))):
        code, text = run_on_pty(base + ["--out", os.path.join(out, "tty%d" % columns)], columns)
        # the last drawing of the line (the pty turns the final newline into \r\n)
        drawn = [seg for seg in text.split("\r") if "6/6" in seg]
        last = drawn[-1].replace("\x1b[K", "") if drawn else text[-300:]
        for want in words:
            if want not in last:
                failures.append("%d columns: the last progress line lacks %r: %r" % (columns, want, last))
        if len(last.rstrip("\n")) > columns:
            failures.append("%d columns: the line is %d long" % (columns, len(last)))
        if code != 0:
            failures.append("mast mc on a pty exited %d: %s" % (code, text[-300:]))
        if columns == 160:
            # the worst clearance shown is the smallest *.min_surface_m of runs.csv
            with open(os.path.join(out, "tty160", "runs.csv")) as f:
                rows = list(csv.DictReader(f))
            best = min((float(v), int(r["run"])) for r in rows for k, v in r.items()
                       if k.endswith(".min_surface_m") and v)
            m = re.search(r"worst clearance ([0-9.e+-]+) m \(run (\d+)\)", last)
            if not m or abs(float(m.group(1)) - best[0]) > 1e-3 * best[0] or int(m.group(2)) != best[1]:
                failures.append("worst clearance shown %r, runs.csv says %.6g m (run %d)" % (m and m.group(0), best[0], best[1]))
    r = subprocess.run(base + ["--out", os.path.join(out, "pipe")], capture_output=True, text=True)
    if r.returncode != 0 or "runs/s" in r.stderr or "[#" in r.stderr or "\r" in r.stderr:
        failures.append("on a pipe: exit %d, stderr %r" % (r.returncode, r.stderr[-300:]))
    # cut the campaign to 3 rows and resume it
    runs = os.path.join(out, "pipe", "runs.csv")
    lines = open(runs).read().splitlines(True)
    open(runs, "w").write("".join(lines[:4]))
    os.remove(os.path.join(out, "pipe", "mc_summary.json"))
    r = subprocess.run([a for a in base if a != "--force"] + ["--out", os.path.join(out, "pipe"), "--resume"],
                       capture_output=True, text=True)
    if r.returncode != 0 or "resuming from 3 of 6 runs" not in r.stderr:
        failures.append("resume: exit %d, stderr %r" % (r.returncode, r.stderr[-300:]))
    for f in failures:
        print("FAIL " + f)
    if not failures:
        print("ok: pty line %r" % last.strip()[:160])
    return 1 if failures else 0

if __name__ == "__main__":
    sys.exit(main())
