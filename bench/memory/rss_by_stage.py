#!/usr/bin/python3
"""Runs a command and reports its resident memory stage by stage: VmRSS sampled every 0.1 s, each sample
tagged with the last progress stage the command printed on stderr ("form factors: 35% ..." gives
"form factors"). Prints every stretch of one stage (a stage that comes back, as in a second replicate, is
a new stretch) with its seconds and the resident memory at its start, end and largest, then the peak
(VmHWM) of the whole run.

Usage: bench/memory/rss_by_stage.py -- build/apps/sylva/sylva run EXP -o OUT --force
"""
import re
import subprocess
import sys
import threading
import time


def read_status(pid, key):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith(key + ":"):
                    return int(line.split()[1]) * 1024
    except OSError:
        return None
    return None


def main():
    args = sys.argv[1:]
    if args and args[0] == "--":
        args = args[1:]
    if not args:
        sys.exit(__doc__)
    p = subprocess.Popen(args, stderr=subprocess.PIPE, text=True, bufsize=1)
    stage = ["start"]
    stretches = []  # [name, from s, to s, rss at start, rss at end, max rss]
    hwm = [0]

    def reader():
        for line in p.stderr:
            sys.stderr.write(line)
            m = re.match(r"^([a-zA-Z][a-zA-Z ]+?):", line.replace("\r", ""))
            if m:
                stage[0] = m.group(1)

    t = threading.Thread(target=reader, daemon=True)
    t.start()
    t0 = time.time()
    while p.poll() is None:
        rss = read_status(p.pid, "VmRSS")
        hwm[0] = max(hwm[0], read_status(p.pid, "VmHWM") or 0)
        now = time.time() - t0
        if rss is not None:
            if not stretches or stretches[-1][0] != stage[0]:
                stretches.append([stage[0], now, now, rss, rss, rss])
            e = stretches[-1]
            e[2], e[4], e[5] = now, rss, max(e[5], rss)
        time.sleep(0.1)
    t.join(timeout=5)
    print(f"{'stage':<24} {'from s':>8} {'to s':>8} {'RSS MB: start':>14} {'end':>6} {'max':>6}")
    for name, a, b, r0, r1, m in stretches:
        print(f"{name:<24} {a:8.1f} {b:8.1f} {r0 / 1e6:14.0f} {r1 / 1e6:6.0f} {m / 1e6:6.0f}")
    print(f"peak resident (VmHWM) {hwm[0] / 1e6:.0f} MB; exit code {p.returncode}")
    sys.exit(p.returncode)


if __name__ == "__main__":
    main()
