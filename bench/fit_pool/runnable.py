#!/usr/bin/env python3
"""Counts the runnable threads of a process while it runs, then over the fit_finish() phase.

  runnable.py sample PID OUT      every 2 ms: "monotonic_seconds runnable_threads" lines
  runnable.py phase LOG OUT       the last phase between instrument.patch's FITDBG finish
                                  start/end lines: mean runnable threads, share with fewer than 2
"""
import collections
import os
import re
import sys
import time


def sample(pid, out_path):
    with open(out_path, "w") as out:
        while True:
            try:
                tids = os.listdir(f"/proc/{pid}/task")
            except FileNotFoundError:
                return
            runnable = 0
            for tid in tids:
                try:
                    with open(f"/proc/{pid}/task/{tid}/stat") as f:
                        runnable += f.read().rsplit(")", 1)[1].split()[0] == "R"
                except (FileNotFoundError, ProcessLookupError, IndexError):
                    pass
            out.write(f"{time.monotonic():.6f} {runnable}\n")
            time.sleep(0.002)


def phase(log_path, samples_path):
    marks = [float(t) for t in re.findall(r"FITDBG finish (?:start|end) ([0-9.]+)", open(log_path).read())]
    begin, end = marks[-2], marks[-1]
    counts = [int(r) for t, r in (line.split() for line in open(samples_path) if line.strip())
              if begin <= float(t) <= end]
    hist = collections.Counter(counts)
    fewer = sum(v for k, v in hist.items() if k < 2) / len(counts)
    print(f"phase {1000 * (end - begin):.0f} ms, {len(counts)} samples, mean runnable "
          f"{sum(counts) / len(counts):.2f}, share with < 2 runnable {fewer:.2f}, {sorted(hist.items())}")


if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[1] not in ("sample", "phase"):
        sys.exit(__doc__)
    (sample if sys.argv[1] == "sample" else phase)(sys.argv[2], sys.argv[3])
