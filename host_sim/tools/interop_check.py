#!/usr/bin/env python3
"""Interop check of the imuq CAN codec against third-party tools (run by `make interop`).

1. `cantools decode --single-line DBC < LOG` must decode every frame of the candump -L log.
2. The values printed by `imuq-canrx --values` (host_sim/transport/can_values.c lines
   "MSG SIGNAL=value ...", decoded by the C library) must equal cantools' physical values
   within one LSB: the DBC factor for integer signals, one float32 ulp for float signals.
   Every signal of the DBC message must be present on both sides.
3. Independently of both, the E2E CRCs (CRC-8/SAE-J1850, CRC-32/AUTOSAR with the data IDs of
   docs/can-protocol.md) are recomputed here from the log bytes, and counters are followed.
4. `tshark -r PCAP -T fields -e can.id -e data.data` must show the same identifiers and bytes,
   frame by frame, as the log (classic and CAN FD).

Usage:
  interop_check.py --dbc docs/imuq.dbc --log build/run/imuq.log
                   (--values FILE | --canrx "build/bin/imuq-canrx --values --log {log}")
                   [--pcap build/run/imuq.pcap] [--cantools PATH] [--tshark PATH]
Exit status 0 when every check passed, 1 otherwise.
"""
import argparse
import re
import shlex
import struct
import subprocess
import sys

import cantools

BASE_ID = 0x100
DATA_ID_BASE = 0x5000
LOG_RE = re.compile(r"^\((\d+)\.(\d+)\)\s+(\S+)\s+([0-9A-Fa-f]+)(##|#)([0-9A-Fa-f]*)\s*$")
VALUES_RE = re.compile(r"\b(IMUQ_[A-Z_]+)((?:\s+[A-Z0-9_]+=\S+)+)")
INVALID_RE = re.compile(r"\bINVALID id=")


def crc8_sae_j1850(data):
    crc = 0xFF
    for b in data:
        crc ^= b
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1D) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
    return crc ^ 0xFF


def crc32_autosar(data):
    crc = 0xFFFFFFFF
    for b in data:
        crc ^= b
        for _ in range(8):
            crc = (crc >> 1) ^ 0xC8DF352F if crc & 1 else crc >> 1
    return crc ^ 0xFFFFFFFF


assert crc8_sae_j1850(b"123456789") == 0x4B
assert crc32_autosar(b"123456789") == 0x1697D06A


def parse_log(path):
    frames = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            m = LOG_RE.match(line)
            if not m:
                raise SystemExit("%s:%d: not a candump -L line: %r" % (path, n, line))
            fd = m.group(5) == "##"
            hexdata = m.group(6)
            if fd:
                hexdata = hexdata[1:]  # the flags nibble
            frames.append({"line": n, "text": line, "id": int(m.group(4), 16),
                           "extended": len(m.group(4)) == 8, "fd": fd,
                           "data": bytes.fromhex(hexdata)})
    return frames


def float32_ulps(a, b):
    def key(x):
        i = struct.unpack("<i", struct.pack("<f", x))[0]
        return i if i >= 0 else -0x80000000 - i
    return abs(key(a) - key(b))


def run_cantools(cantools_cmd, dbc, log):
    with open(log) as f:
        out = subprocess.run(shlex.split(cantools_cmd) + ["decode", "--single-line", "-m",
                                                          "0x1FFFFFF0", dbc],
                             stdin=f, capture_output=True, text=True, check=False)
    if out.returncode != 0:
        raise SystemExit("cantools decode failed (%d): %s" % (out.returncode, out.stderr))
    decoded = []
    for line in out.stdout.splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        if " :: " not in line:
            decoded.append((line, None, "not decoded"))
            continue
        head, body = line.split(" :: ", 1)
        m = re.match(r"^(IMUQ_[A-Z_]+)\((.*)\)$", body)
        if not m:
            decoded.append((line, None, body))
            continue
        sigs = {}
        for item in m.group(2).split(", "):
            name, val = item.split(": ", 1)
            sigs[name] = float(val.split(" ")[0])
        decoded.append((line, (m.group(1), sigs), None))
    return decoded


def read_values(args):
    if args.values:
        with (sys.stdin if args.values == "-" else open(args.values)) as f:
            text = f.read()
    else:
        cmd = args.canrx.replace("{log}", args.log)
        out = subprocess.run(shlex.split(cmd), capture_output=True, text=True, check=False)
        text = out.stdout
        if out.returncode != 0:
            print("interop: note: '%s' exited with %d" % (cmd, out.returncode))
    rows = []
    for line in text.splitlines():
        if INVALID_RE.search(line):
            rows.append(("INVALID", {}, line))
            continue
        m = VALUES_RE.search(line)
        if not m:
            continue
        sigs = {}
        for tok in m.group(2).split():
            k, v = tok.split("=", 1)
            sigs[k] = v
        rows.append((m.group(1), sigs, line))
    return rows


def check_e2e(frames, db):
    """Recomputes CRCs and follows counters; returns (crc_errors, lost, checked)."""
    crc_errors = 0
    lost = 0
    checked = 0
    last = {}
    for fr in frames:
        off = fr["id"] - BASE_ID
        if off < 0 or off >= 0x60:
            continue
        msg, node = off >> 4, off & 0xF
        d = fr["data"]
        did = DATA_ID_BASE + 0x100 * msg + node
        did_b = bytes([did & 0xFF, did >> 8])
        if msg == 0:
            continue
        if msg == 5:
            if len(d) != 64:
                crc_errors += 1
                continue
            ok = struct.unpack("<I", d[0:4])[0] == crc32_autosar(did_b + d[4:64])
            counter, wrap = d[4], 256
        else:
            if len(d) != 8:
                crc_errors += 1
                continue
            ok = d[0] == crc8_sae_j1850(did_b + d[1:8])
            counter, wrap = d[1] & 0xF, 16
        checked += 1
        if not ok:
            crc_errors += 1
            print("interop: CRC mismatch at log line %d: %s" % (fr["line"], fr["text"]))
            continue
        key = (msg, node)
        if key in last and (counter - last[key]) % wrap != 1:
            lost += (counter - last[key] - 1) % wrap
        last[key] = counter
    return crc_errors, lost, checked


def run_tshark(tshark, pcap, frames):
    out = subprocess.run([tshark, "-r", pcap, "-T", "fields", "-e", "can.id", "-e", "data.data"],
                         capture_output=True, text=True, check=False)
    if out.returncode != 0:
        print("interop: tshark failed (%d): %s" % (out.returncode, out.stderr.strip()))
        return False
    rows = [ln.split("\t") for ln in out.stdout.splitlines() if ln.strip()]
    ok = len(rows) == len(frames)
    if not ok:
        print("interop: tshark shows %d frames, the log %d" % (len(rows), len(frames)))
    bad = 0
    fd = 0
    for i, (row, fr) in enumerate(zip(rows, frames)):
        tid = int(row[0], 0) if row[0] else -1
        tdata = bytes.fromhex(row[1]) if len(row) > 1 and row[1] else b""
        fd += 1 if fr["fd"] else 0
        if tid != fr["id"] or tdata != fr["data"]:
            bad += 1
            if bad <= 5:
                print("interop: tshark frame %d: id %s data %s; log line %d: %s"
                      % (i + 1, row[0], row[1] if len(row) > 1 else "", fr["line"], fr["text"]))
    print("interop: tshark: %d/%d frames with the same ID and bytes as the log (%d CAN FD)"
          % (min(len(rows), len(frames)) - bad, len(frames), fd))
    return ok and bad == 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dbc", required=True)
    ap.add_argument("--log", required=True)
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--values", help="file with imuq-canrx --values output ('-': stdin)")
    src.add_argument("--canrx", help="command printing the values; {log} is replaced")
    ap.add_argument("--pcap")
    ap.add_argument("--cantools", default="cantools")
    ap.add_argument("--tshark", default="tshark")
    args = ap.parse_args()

    db = cantools.database.load_file(args.dbc)
    frames = parse_log(args.log)
    ok = True
    if not frames:
        print("interop: %s holds no frames" % args.log)
        return 1

    # 1. cantools decodes every frame
    dec = run_cantools(args.cantools, args.dbc, args.log)
    failed = [d for d in dec if d[1] is None]
    n_dec = len(dec) - len(failed)
    print("interop: cantools decoded %d/%d frames of %s" % (n_dec, len(frames), args.log))
    for line, _, why in failed[:5]:
        print("interop:   not decoded (%s): %s" % (why, line))
    ok = ok and not failed and len(dec) == len(frames)

    # 2. values equal imuq-canrx --values within one LSB
    rows = read_values(args)
    if len(rows) != len(frames):
        print("interop: imuq-canrx printed %d value lines for %d frames" % (len(rows), len(frames)))
        ok = False
    mism = 0
    worst = 0.0
    compared = 0
    for i, (d, r) in enumerate(zip(dec, rows)):
        if d[1] is None:
            continue
        name, csigs = d[1]
        rname, rsigs, rline = r
        if rname != name:
            mism += 1
            if mism <= 5:
                print("interop: frame %d: cantools %s, imuq-canrx %r" % (i + 1, name, rline))
            continue
        msg = db.get_message_by_name(name)
        for sig in msg.signals:
            if sig.name not in csigs or sig.name not in rsigs:
                mism += 1
                if mism <= 5:
                    print("interop: frame %d: %s missing (%s)" % (i + 1, sig.name, rline))
                continue
            a = csigs[sig.name]
            b = float(rsigs[sig.name])
            compared += 1
            if sig.is_float:
                lsb = float32_ulps(a, b)
            else:
                lsb = abs(a - b) / sig.scale
            worst = max(worst, lsb)
            if lsb > 1.0 + 1e-9:
                mism += 1
                if mism <= 5:
                    print("interop: frame %d %s.%s: cantools %r, imuq-canrx %r (%.3g LSB)"
                          % (i + 1, name, sig.name, a, b, lsb))
    print("interop: %d signal values compared, %d mismatches, largest difference %.3g LSB"
          % (compared, mism, worst))
    ok = ok and mism == 0 and compared > 0

    # 3. E2E recomputed independently
    crc_errors, lost, checked = check_e2e(frames, db)
    print("interop: E2E recomputed in Python: %d protected frames, %d CRC errors, %d lost"
          % (checked, crc_errors, lost))
    ok = ok and crc_errors == 0

    # 4. tshark sees the same frames in the pcap
    if args.pcap:
        ok = run_tshark(args.tshark, args.pcap, frames) and ok

    print("interop: %s" % ("PASS" if ok else "FAIL"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
