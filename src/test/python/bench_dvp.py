#!/usr/bin/env python3
"""Times dv-processing reading every event of an AEDAT 4.0 file (median and best of runs after a warm-up),
to compare with `aerkit bench read` on the same file and machine. Usage: bench_dvp.py FILE [RUNS]"""
import statistics
import sys
import time

import dv_processing as dv


def read_all(path):
    rec = dv.io.MonoCameraRecording(path)
    n = 0
    while True:
        b = rec.getNextEventBatch()
        if b is None:
            return n
        n += b.size()


def main(path, runs=5):
    read_all(path)
    secs = []
    n = 0
    for _ in range(runs):
        t0 = time.perf_counter()
        n = read_all(path)
        secs.append(time.perf_counter() - t0)
    med = statistics.median(secs)
    print('{"file": "%s", "events": %d, "seconds": %.4f, "mev_per_s": %.2f, "best_mev_per_s": %.2f}'
          % (path, n, med, n / med / 1e6, n / min(secs) / 1e6))


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 5)
