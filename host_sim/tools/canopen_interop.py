#!/usr/bin/env python3
"""CANopen interop check (run by `make interop`): the real `canopen` package (PyPI) loads
docs/imuq.eds and decodes the TPDOs of a candump -L log written by `imuq-sim --protocol canopen`.

1. canopen.import_od parses docs/imuq.eds without error; a RemoteNode with that dictionary
   builds its TPDO maps from the EDS (node.tpdo.read(from_od=True)), nothing hard-coded here.
2. Every TPDO frame of the log is fed to the canopen network (Network.notify); each map's
   callback must fire, and the raw values it decodes with the EDS mapping equal those of
   `imuq-canrx --protocol canopen --values` (decoded by the C side) exactly.
3. With --csv (imuq-sim --csv of the same run): the quaternion (EDS Factor 2^-14) and the
   Euler angles (Factor 0.01 deg) of every TPDO1 / TPDO4, in physical units as canopen
   computes them, are within one LSB of the filter estimate imuq sent (plus the CSV's
   rounding to 1e-4 deg).
4. The boot-up message comes first and the heartbeats follow at the EDS period (0x1017).

Usage: canopen_interop.py --eds docs/imuq.eds --log LOG --canrx "imuq-canrx ... {log}"
                          [--csv orientation.csv --t0-us 1700000000000000] [--node 10]
Exit status 0 when every check passed, 1 otherwise."""
import argparse
import math
import re
import shlex
import subprocess
import sys

import canopen

LOG_RE = re.compile(r"^\((\d+)\.(\d+)\)\s+(\S+)\s+([0-9A-Fa-f]{3})#([0-9A-Fa-f]*)\s*$")
QUAT_LSB = 1.0 / 16384.0
EULER_LSB_DEG = 0.01
CSV_ROUND_DEG = 5e-5


def quat_of_euler(r, p, y):
    cr, sr = math.cos(r / 2), math.sin(r / 2)
    cp, sp = math.cos(p / 2), math.sin(p / 2)
    cy, sy = math.cos(y / 2), math.sin(y / 2)
    return (cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--eds", required=True)
    ap.add_argument("--log", required=True)
    ap.add_argument("--canrx", required=True)
    ap.add_argument("--csv")
    ap.add_argument("--t0-us", type=int, default=1700000000000000)
    ap.add_argument("--node", type=int, default=10)
    a = ap.parse_args()
    problems = []

    od = canopen.import_od(a.eds, a.node)
    network = canopen.Network()
    node = canopen.RemoteNode(a.node, od)
    network.add_node(node)
    node.tpdo.read(from_od=True)
    maps = [node.tpdo[k] for k in range(1, 5)]
    decoded = []  # (ts, map number, [raw...], [phys...])

    def make_cb(k):
        def cb(m):
            decoded.append((current_ts[0], k, [v.raw for v in m.map], [v.phys for v in m.map]))
        return cb

    current_ts = [0]
    for k, m in enumerate(maps, 1):
        if not m.enabled:
            problems.append("TPDO%d is not enabled in the EDS" % k)
        m.add_callback(make_cb(k))
    print("canopen %s: %s loaded, %d objects; TPDO COB-IDs %s" % (
        canopen.__version__, a.eds, len(od),
        ", ".join("0x%03X" % m.cob_id for m in maps)))

    heartbeats = []
    frames = 0
    pdo_frames = 0
    with open(a.log) as f:
        for n, line in enumerate(f, 1):
            mt = LOG_RE.match(line.strip())
            if mt is None:
                problems.append("%s:%d: not a standard-ID classic frame" % (a.log, n))
                continue
            ts = int(mt.group(1)) * 1000000 + int(mt.group(2))
            cid = int(mt.group(4), 16)
            data = bytearray.fromhex(mt.group(5))
            frames += 1
            if cid == 0x700 + a.node:
                heartbeats.append((ts, data))
                continue
            current_ts[0] = ts
            before = len(decoded)
            network.notify(cid, data, ts / 1e6)
            if any(cid == m.cob_id for m in maps):
                pdo_frames += 1
                if len(decoded) != before + 1:
                    problems.append("%s:%d: canopen did not decode TPDO 0x%03X" % (a.log, n, cid))
    print("log: %d frames, %d TPDOs decoded by canopen with the EDS mapping" % (frames, len(decoded)))

    res = subprocess.run([x.replace("{log}", a.log) for x in shlex.split(a.canrx)],
                         stdout=subprocess.PIPE, text=True)
    ours = []
    for line in res.stdout.splitlines():
        parts = line.split()
        if len(parts) >= 3 and parts[2].startswith("TPDO"):
            ours.append((int(parts[2][4]), [int(x) for x in parts[4:]]))
    if len(ours) != len(decoded):
        problems.append("imuq-canrx printed %d TPDOs, canopen decoded %d" % (len(ours), len(decoded)))
    mism = 0
    for (k1, raw1), (_, k2, raw2, _) in zip(ours, decoded):
        if k1 != k2 or list(raw1) != [int(x) for x in raw2]:
            mism += 1
            if mism <= 5:
                problems.append("TPDO%d: imuq-canrx %r, canopen TPDO%d %r" % (k1, raw1, k2, raw2))
    print("raw values: %d TPDOs compared with imuq-canrx, %d mismatches" % (min(len(ours), len(decoded)), mism))

    if a.csv:
        est = {}
        with open(a.csv) as f:
            next(f)
            for line in f:
                c = line.strip().split(",")
                est[round(float(c[0]), 4)] = [float(x) for x in c[4:7]]
        worst_q = worst_e = 0.0
        nq = ne = 0
        for ts, k, raw, phys in decoded:
            key = round((ts - a.t0_us) / 1e6, 4)
            if key not in est:
                problems.append("TPDO%d at t=%.4f s has no CSV row" % (k, key))
                continue
            deg = est[key]
            if k == 1:
                q = quat_of_euler(*[math.radians(d) for d in deg])
                dot = sum(x * y for x, y in zip(q, phys))
                s = 1.0 if dot >= 0 else -1.0
                tol = QUAT_LSB + 2 * math.radians(CSV_ROUND_DEG)
                err = max(abs(s * qe - p) for qe, p in zip(q, phys))
                worst_q = max(worst_q, err / tol)
                nq += 1
                if err > tol:
                    problems.append("TPDO1 at t=%.4f: quaternion %r vs estimate %r" % (key, phys, q))
            elif k == 4:
                for d_est, d_pdo in zip(deg, phys[:3]):
                    diff = abs((d_pdo - d_est + 180.0) % 360.0 - 180.0)
                    tol = EULER_LSB_DEG + CSV_ROUND_DEG + 1e-9
                    worst_e = max(worst_e, diff / tol)
                    if diff > tol:
                        problems.append("TPDO4 at t=%.4f: %r deg vs estimate %r" % (key, phys[:3], deg))
                        break
                ne += 1
        print("physical values: %d quaternions and %d Euler triples within one LSB of the "
              "estimate sent (worst %.2f / %.2f of the bound)" % (nq, ne, worst_q, worst_e))
        if nq == 0 or ne == 0:
            problems.append("no TPDO1 / TPDO4 compared with the CSV")

    period_ms = od[0x1017].default
    if not heartbeats or heartbeats[0][1] != bytearray([0]):
        problems.append("the first message of node %d is not a boot-up" % a.node)
    else:
        gaps = [(t2 - t1) / 1000.0 for (t1, _), (t2, _) in zip(heartbeats[1:], heartbeats[2:])]
        states = {d[0] for _, d in heartbeats[1:]}
        if gaps and (min(gaps) < period_ms - 5 or max(gaps) > period_ms + 5):
            problems.append("heartbeat gaps %.1f..%.1f ms, EDS period %d ms" % (min(gaps), max(gaps), period_ms))
        print("heartbeat: boot-up, then %d heartbeats (states %s), period %s ms (EDS 0x1017 = %d)" % (
            len(heartbeats) - 1, sorted(states), "%.1f" % (sum(gaps) / len(gaps)) if gaps else "-", period_ms))
    if not decoded:
        problems.append("no TPDO decoded")
    for p in problems[:30]:
        print("FAIL " + p)
    print("canopen interop: %s" % ("PASS" if not problems else "FAIL (%d problems)" % len(problems)))
    return 0 if not problems else 1


if __name__ == "__main__":
    sys.exit(main())
