"""The host's loop of issue 20's Python target: a scenario advanced in 1 s host steps, every
body's state read once per step with the bulk call (body_states into a reused array), and the
CPU time it took. build/mast_loop_cpu is the same loop in C; the target is Python at most 2x C.
Measure on a quiet machine.

usage: python3 bench_loop.py [SCENARIO [REPEATS]]   (MAST_LIBRARY=/path/to/libmast.so)
"""

import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mast  # noqa: E402


def main(path, repeats):
    best, checksum = float("inf"), 0.0
    try:
        import numpy  # noqa: F401
        use_numpy = True
    except ImportError:
        use_numpy = False
    for _ in range(repeats):
        with mast.Sim.from_file(path, numpy=use_numpy) as sim:
            t_end = sim.end_time
            out = None
            if use_numpy:
                import numpy
                out = numpy.empty((sim.body_count, mast.STATE_COLUMNS))
            c0 = time.process_time()
            k = 1
            while k <= t_end:
                sim.advance_to(float(k))
                rows = sim.body_states(out)
                checksum += rows[0, 0]
                k += 1
            best = min(best, time.process_time() - c0)
    print("Python loop (%s): 1 s host steps, body_states each step: %.3f s CPU (best of %d; "
          "checksum %.6e)" % ("numpy" if use_numpy else "memoryview", best, repeats, checksum))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "scenarios/vega_ssms.json",
         int(sys.argv[2]) if len(sys.argv) > 2 else 3)
