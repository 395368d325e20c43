#!/usr/bin/env python3
"""Compares the example firmware's printed quaternions with the host replay of the same samples.

    firmware_vs_host.py FIRMWARE_OUTPUT REPLAY_CSV [--tol 1e-5]

FIRMWARE_OUTPUT: what examples/firmware printed on its USART ("q <k> <w> <x> <y> <z> ...",
a header naming the sample count, "done" last). REPLAY_CSV: imuq-replay's output (t,qw,qx,qy,qz,
one row per input sample). Every printed quaternion must match replay row k within --tol in each
component (no sign flip allowed: both run the same filter). Exit 0 when it does, 1 otherwise."""
import argparse
import re
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("firmware")
    ap.add_argument("replay")
    ap.add_argument("--tol", type=float, default=1e-5)
    a = ap.parse_args()
    with open(a.firmware, encoding="ascii", errors="replace") as f:
        fw = f.read().splitlines()
    with open(a.replay, encoding="ascii") as f:
        rows = [list(map(float, r.split(",")[1:5])) for r in f.read().splitlines()[1:] if r]
    m = re.search(r"robust filter, (\d+) samples at ([0-9.]+) Hz", fw[0] if fw else "")
    problems = []
    if not m:
        problems.append("no header line")
    elif int(m.group(1)) != len(rows):
        problems.append(f"firmware replayed {m.group(1)} samples, host {len(rows)}")
    if not fw or fw[-1].strip() != "done":
        problems.append("firmware output does not end with 'done'")
    worst, worst_k, n = 0.0, -1, 0
    for line in fw:
        p = line.split()
        if not p or p[0] != "q":
            if line.strip() not in ("done",) and not line.startswith("imuq example"):
                problems.append(f"unexpected line: {line.strip()}")
            continue
        k = int(p[1])
        q = [float(x) for x in p[2:6]]
        if k >= len(rows):
            problems.append(f"sample {k} is not in the replay")
            continue
        d = max(abs(x - y) for x, y in zip(q, rows[k]))
        n += 1
        if d > worst:
            worst, worst_k = d, k
        if d > a.tol:
            problems.append(f"sample {k}: firmware {q} host {rows[k]} (max diff {d:.2e})")
    if n == 0:
        problems.append("no quaternion printed")
    print(f"firmware_vs_host: {n} quaternions compared, max component difference {worst:.2e}"
          f" (sample {worst_k}), tolerance {a.tol:g}")
    for p in problems[:20]:
        print("  " + p)
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
