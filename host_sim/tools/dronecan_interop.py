#!/usr/bin/env python3
"""DroneCAN interop check (run by `make interop`): the real `dronecan` package (PyPI) reads a
candump -L log written by `imuq-sim --protocol dronecan`.

1. Every transfer of the log is reassembled by dronecan.transport.Transfer.from_frames, which
   checks the tail bytes and the transfer CRC (seeded with the data type signature); a single
   failure fails the check. Frames are grouped per CAN identifier, start to end of transfer.
2. dronecan names the data type of every transfer; each must be one imuq sends.
3. The values dronecan decodes equal those `imuq-canrx --protocol dronecan --values` prints
   (decoded by the C library), transfer by transfer, exactly as float32 (float16 and float32
   decode exactly on both sides; imuq-canrx prints %.9g, which round-trips a float32), and the counts per type match.
4. With --csv (imuq-sim --csv of the same run): the orientation of every Solution, as decoded
   by dronecan, is within the float16 resolution of the filter estimate imuq sent: the
   rotation angle between them is at most 2 |dq| + the CSV rounding, where |dq| is the norm
   of half a float16 ulp per component.

Usage: dronecan_interop.py --log LOG --canrx "imuq-canrx --protocol dronecan --values --log {log}"
                           [--csv orientation.csv --t0-us 1700000000000000]
Exit status 0 when every check passed, 1 otherwise."""
import argparse
import math
import re
import shlex
import struct
import subprocess
import sys

import dronecan
from dronecan.transport import Frame, Transfer, TransferError

LOG_RE = re.compile(r"^\((\d+)\.(\d+)\)\s+(\S+)\s+([0-9A-Fa-f]{8})#([0-9A-Fa-f]*)\s*$")
EXPECTED = {
    "uavcan.equipment.ahrs.Solution",
    "uavcan.equipment.ahrs.RawIMU",
    "uavcan.equipment.ahrs.MagneticFieldStrength2",
    "uavcan.protocol.NodeStatus",
    "uavcan.protocol.GetNodeInfo",
}


def transfers_from_log(path, problems):
    """Yields (ts_us, Transfer) in completion order."""
    open_ = {}
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            m = LOG_RE.match(line)
            if m is None:
                problems.append("%s:%d: not an extended-ID classic frame: %s" % (path, n, line))
                continue
            ts = int(m.group(1)) * 1000000 + int(m.group(2))
            cid = int(m.group(4), 16)
            data = bytes.fromhex(m.group(5))
            if not data:
                problems.append("%s:%d: empty frame" % (path, n))
                continue
            tail = data[-1]
            if tail & 0x80:
                open_[cid] = (ts, [])
            if cid not in open_:
                problems.append("%s:%d: frame without a start of transfer" % (path, n))
                continue
            open_[cid][1].append(Frame(cid, data, ts_monotonic=ts, canfd=False))
            if tail & 0x40:
                t0, frames = open_.pop(cid)
                t = Transfer()
                try:
                    t.from_frames(frames)
                except TransferError as e:
                    problems.append("%s:%d: dronecan rejected the transfer: %s" % (path, n, e))
                    continue
                yield t0, t
    for cid in open_:
        problems.append("transfer on %08X never ended" % cid)


def flat(v):
    try:
        return [float(x) for x in v]  # dronecan ArrayValue, list
    except TypeError:
        return [float(v)]


def fields_of(t):
    """(type name, {field: [values]}) of a decoded transfer, with the names imuq-canrx prints."""
    p = t.payload
    name = dronecan.get_dronecan_data_type(p).full_name
    if name == "uavcan.equipment.ahrs.Solution":
        return name, {"usec": [p.timestamp.usec], "orientation_xyzw": flat(p.orientation_xyzw),
                      "angular_velocity": flat(p.angular_velocity),
                      "linear_acceleration": flat(p.linear_acceleration)}
    if name == "uavcan.equipment.ahrs.RawIMU":
        return name, {"usec": [p.timestamp.usec],
                      "integration_interval": [p.integration_interval],
                      "rate_gyro_latest": flat(p.rate_gyro_latest),
                      "rate_gyro_integral": flat(p.rate_gyro_integral),
                      "accelerometer_latest": flat(p.accelerometer_latest),
                      "accelerometer_integral": flat(p.accelerometer_integral)}
    if name == "uavcan.equipment.ahrs.MagneticFieldStrength2":
        return name, {"sensor_id": [p.sensor_id], "magnetic_field_ga": flat(p.magnetic_field_ga)}
    if name == "uavcan.protocol.NodeStatus":
        return name, {"uptime_sec": [p.uptime_sec], "health": [p.health], "mode": [p.mode],
                      "sub_mode": [p.sub_mode],
                      "vendor_specific_status_code": [p.vendor_specific_status_code]}
    return name, {}


def f32(x):
    """x rounded to float32: imuq-canrx prints %.9g of float32 values, which round-trips."""
    return struct.unpack("<f", struct.pack("<f", x))[0] if abs(x) < 3.4e38 else x


INT_KEYS = {"usec", "sensor_id", "uptime_sec", "health", "mode", "sub_mode",
            "vendor_specific_status_code"}


def same(key, x, y):
    if key in INT_KEYS:
        return x == y  # integers below 2^53: exact in a double
    return f32(x) == f32(y) or (math.isnan(x) and math.isnan(y))


def parse_canrx(text):
    out = []
    for line in text.splitlines():
        parts = line.split()
        if len(parts) < 4 or not parts[3].startswith("uavcan."):
            continue
        name = parts[3].replace(".Response", "")
        vals = {}
        for kv in parts[4:]:
            if "=" not in kv:
                continue
            k, v = kv.split("=", 1)
            try:
                vals[k] = [float(x) for x in v.split(",")]
            except ValueError:
                vals[k] = v
        out.append((name, vals))
    return out


def euler_to_quat(roll, pitch, yaw):
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy)


def f16_ulp(x):
    a = abs(x)
    if a < 2.0 ** -14:
        return 2.0 ** -24
    return 2.0 ** (math.floor(math.log2(a)) - 10)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--log", required=True)
    ap.add_argument("--canrx", required=True)
    ap.add_argument("--csv")
    ap.add_argument("--t0-us", type=int, default=1700000000000000)
    a = ap.parse_args()
    problems = []
    decoded = list(transfers_from_log(a.log, problems))
    counts = {}
    ours = []
    for ts, t in decoded:
        name, vals = fields_of(t)
        if name not in EXPECTED:
            problems.append("unexpected data type %s" % name)
        counts[name] = counts.get(name, 0) + 1
        ours.append((name, vals, t))
    print("dronecan %s: %d transfers reassembled and CRC-checked, %d rejected" %
          (dronecan.__version__, len(decoded), len([p for p in problems if "rejected" in p])))
    for k in sorted(counts):
        print("  %-46s %d" % (k, counts[k]))

    cmd = [x.replace("{log}", a.log) for x in shlex.split(a.canrx)]
    res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    theirs = parse_canrx(res.stdout)
    if len(theirs) != len(ours):
        problems.append("imuq-canrx printed %d transfers, dronecan decoded %d" %
                        (len(theirs), len(ours)))
    mismatches = 0
    for i, ((n1, v1, _), (n2, v2)) in enumerate(zip(ours, theirs)):
        if n1 != n2:
            problems.append("transfer %d: dronecan %s, imuq-canrx %s" % (i, n1, n2))
            mismatches += 1
            continue
        for k, vals in v1.items():
            other = v2.get(k)
            if other is None or len(other) != len(vals) or any(
                    not same(k, x, y) for x, y in zip(vals, other)):
                if mismatches < 10:
                    problems.append("transfer %d %s.%s: dronecan %r, imuq-canrx %r" %
                                    (i, n1, k, vals, other))
                mismatches += 1
    print("values: %d transfers compared field by field with imuq-canrx, %d mismatches" %
          (min(len(ours), len(theirs)), mismatches))

    if a.csv:
        est = {}
        with open(a.csv) as f:
            next(f)
            for line in f:
                c = line.strip().split(",")
                est[round(float(c[0]), 4)] = [math.radians(float(x)) for x in c[4:7]]
        worst = 0.0
        n = 0
        for name, vals, t in ours:
            if name != "uavcan.equipment.ahrs.Solution":
                continue
            key = round((vals["usec"][0] - a.t0_us) / 1e6, 4)
            if key not in est:
                problems.append("Solution at t=%.4f s has no CSV row" % key)
                continue
            x, y, z, w = vals["orientation_xyzw"]
            q = euler_to_quat(*est[key])
            dq = math.sqrt(sum((f16_ulp(c) / 2) ** 2 for c in (w, x, y, z)))
            nq = math.sqrt(w * w + x * x + y * y + z * z)
            dot = abs(q[0] * w + q[1] * x + q[2] * y + q[3] * z) / nq
            ang = 2 * math.acos(min(1.0, dot))
            tol = 2 * dq / nq + 3 * math.radians(5e-5) + 1e-9
            worst = max(worst, ang / tol)
            n += 1
            if ang > tol:
                if len(problems) < 20:
                    problems.append("Solution at t=%.4f s: %.3g rad from the estimate (bound %.3g)"
                                    % (key, ang, tol))
        print("orientation: %d Solutions within float16 resolution of the estimate sent "
              "(worst %.2f of the bound)" % (n, worst))
        if n == 0:
            problems.append("no Solution compared with the CSV")
    if not ours:
        problems.append("no transfer in %s" % a.log)
    for p in problems[:30]:
        print("FAIL " + p)
    print("dronecan interop: %s" % ("PASS" if not problems else "FAIL (%d problems)" % len(problems)))
    return 0 if not problems else 1


if __name__ == "__main__":
    sys.exit(main())
