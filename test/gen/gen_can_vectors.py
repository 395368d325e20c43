#!/usr/bin/env python3
"""Generates test/ref/can_vectors.h: CAN frames of the imuq message set, encoded by cantools
from docs/imuq.dbc (so the C encoder is pinned to the DBC, not to itself), with the E2E CRCs
computed by the independent Python implementation below.

Usage (from the top directory, cantools installed, e.g. by `make interop`'s venv):
    build/venv/bin/python test/gen/gen_can_vectors.py > test/ref/can_vectors.h
"""
import math
import struct
import sys

import cantools

BASE_ID = 0x100
DATA_ID_BASE = 0x5000


def crc8_sae_j1850(data):
    crc = 0xFF
    for b in data:
        crc ^= b
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1D) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
    return crc ^ 0xFF


def crc32_autosar(data):
    # straight (non-reflected) register, with explicit bit reversal of input and output,
    # so it is a different implementation from the C one
    def rev(v, n):
        return int(format(v, "0%db" % n)[::-1], 2)
    crc = 0xFFFFFFFF
    for b in data:
        crc ^= rev(b, 8) << 24
        for _ in range(8):
            crc = ((crc << 1) ^ 0xF4ACFB13) & 0xFFFFFFFF if crc & 0x80000000 else (crc << 1) & 0xFFFFFFFF
    return rev(crc, 32) ^ 0xFFFFFFFF


assert crc8_sae_j1850(b"123456789") == 0x4B
assert crc32_autosar(b"123456789") == 0x1697D06A

MSG = {"IMUQ_QUAT": 0, "IMUQ_EULER": 1, "IMUQ_GYRO": 2, "IMUQ_ACCEL": 3, "IMUQ_STATUS": 4,
       "IMUQ_FD_STATE": 5}


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def cfloat(x):
    return repr(f32(x)) + "f" if "e" in repr(f32(x)) or "." in repr(f32(x)) else repr(f32(x)) + ".0f"


def values(quat=(1, 0, 0, 0), euler=(0, 0, 0), gyr=(0, 0, 0), acc=(0, 0, 0), flags=0, rej=0,
           err=0, samples=0, ts=0):
    q = ", ".join(cfloat(c) for c in quat)
    e = ", ".join(cfloat(c) for c in euler)
    g = ", ".join(cfloat(c) for c in gyr)
    a = ", ".join(cfloat(c) for c in acc)
    return "{{%s}, {%s}, {%s}, {%s}, 0x%XU, %dU, %dU, %dU, 0x%XU}" % (q, e, g, a, flags, rej, err,
                                                                     samples, ts)


def main():
    db = cantools.database.load_file("docs/imuq.dbc")
    cases = []

    def add(name, node, counter, raw, vals, comment):
        m = db.get_message_by_name(name)
        msg = MSG[name]
        data = bytearray(db.encode_message(name, raw, scaling=False, strict=True))
        data_id = DATA_ID_BASE + 0x100 * msg + node
        did = bytes([data_id & 0xFF, data_id >> 8])
        if name == "IMUQ_FD_STATE":
            crc = crc32_autosar(did + bytes(data[4:64]))
            data[0:4] = struct.pack("<I", crc)
        elif name != "IMUQ_QUAT":
            data[0] = crc8_sae_j1850(did + bytes(data[1:8]))
        # decode back with the DBC: the bytes mean what the raw values say
        back = db.decode_message(name, bytes(data), decode_choices=False, scaling=False)
        for k, v in raw.items():
            if k.endswith("_CRC"):
                continue
            assert (f32(v) == back[k]) if isinstance(v, float) else (v == back[k]), (k, v, back[k])
        cases.append((comment, msg, node, counter, vals, m.frame_id + node, m.length, data))

    s = 2.0 ** -14
    # ---- quaternion (no E2E)
    for node, raw in ((0, (16384, 0, 0, 0)), (1, (32767, -32767, 12345, -1)),
                      (15, (-16384, 8192, -8192, 11585))):
        add("IMUQ_QUAT", node, 0, dict(zip(("QW", "QX", "QY", "QZ"), raw)),
            values(quat=[r * s for r in raw]), "quat %s node %d" % (raw, node))
    # ---- Euler: raw centi-degrees, C input in rad
    cd = math.pi / 18000.0
    for node, ctr, raw in ((0, 0, (0, 0, 0)), (15, 15, (18000, -9000, -18000)),
                           (2, 7, (32767, -32767, 1))):
        r = {"EULER_COUNTER": ctr, "ROLL": raw[0], "PITCH": raw[1], "YAW": raw[2], "EULER_CRC": 0}
        add("IMUQ_EULER", node, ctr, r, values(euler=[x * cd for x in raw]),
            "euler %s cdeg node %d counter %d" % (raw, node, ctr))
    # ---- gyro: 0.001 rad/s
    for node, ctr, raw in ((0, 1, (32767, -32767, 0)), (5, 14, (1, -1, 1234))):
        r = {"GYRO_COUNTER": ctr, "GYRO_X": raw[0], "GYRO_Y": raw[1], "GYRO_Z": raw[2],
             "GYRO_CRC": 0}
        add("IMUQ_GYRO", node, ctr, r, values(gyr=[x * 0.001 for x in raw]),
            "gyro %s mrad/s node %d counter %d" % (raw, node, ctr))
    # ---- accel: 0.01 m/s^2
    for node, ctr, raw in ((0, 2, (981, -981, 32767)), (7, 9, (-32767, 0, -1))):
        r = {"ACCEL_COUNTER": ctr, "ACCEL_X": raw[0], "ACCEL_Y": raw[1], "ACCEL_Z": raw[2],
             "ACCEL_CRC": 0}
        add("IMUQ_ACCEL", node, ctr, r, values(acc=[x * 0.01 for x in raw]),
            "accel %s cm/s^2 node %d counter %d" % (raw, node, ctr))
    # ---- status
    for node, ctr, fl, rej, err, smp in ((0, 3, 0xA5C3, 255, 0, 65535), (12, 0, 0, 1, 254, 0x1234)):
        r = {"STATUS_COUNTER": ctr, "FILTER_FLAGS": fl, "REJECTED_SAMPLES": rej,
             "ERROR_COUNT": err, "SAMPLE_COUNT": smp, "STATUS_CRC": 0}
        add("IMUQ_STATUS", node, ctr, r, values(flags=fl, rej=rej, err=err, samples=smp),
            "status flags 0x%04X rejected %d errors %d samples %d node %d counter %d"
            % (fl, rej, err, smp, node, ctr))
    # ---- FD state
    for node, ctr, q, e, g, a, fl, ts in (
            (9, 255, (0.5, 0.5, -0.5, 0.5), (1.0, -0.5, 3.0), (-100.25, 1e-3, 7.0),
             (9.80665, -0.125, 1e6), 0xBEEF, 0xDEADBEEF),
            (0, 0, (1.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), 0, 0)):
        r = {"FD_CRC": 0, "FD_COUNTER": ctr, "FD_FLAGS": fl, "FD_TIMESTAMP": ts}
        for k, v in zip(("FD_QW", "FD_QX", "FD_QY", "FD_QZ"), q):
            r[k] = f32(v)
        for k, v in zip(("FD_ROLL", "FD_PITCH", "FD_YAW"), e):
            r[k] = f32(v)
        for k, v in zip(("FD_GYRO_X", "FD_GYRO_Y", "FD_GYRO_Z"), g):
            r[k] = f32(v)
        for k, v in zip(("FD_ACCEL_X", "FD_ACCEL_Y", "FD_ACCEL_Z"), a):
            r[k] = f32(v)
        add("IMUQ_FD_STATE", node, ctr, r, values(quat=q, euler=e, gyr=g, acc=a, flags=fl, ts=ts),
            "fd state node %d counter %d" % (node, ctr))

    out = sys.stdout
    out.write("/* Generated by test/gen/gen_can_vectors.py from docs/imuq.dbc (cantools %s): do not "
              "edit.\n * Frames of the imuq CAN message set at base 0x100, 11-bit IDs. */\n"
              % cantools.__version__)
    out.write("#ifndef IMUQ_TEST_CAN_VECTORS_H\n#define IMUQ_TEST_CAN_VECTORS_H\n\n")
    out.write('#include "imuq/can.h"\n\n')
    out.write("typedef struct can_vector {\n    const char *what;\n    imuq_can_msg_t msg;\n"
              "    uint8_t node;\n    uint8_t counter;\n    imuq_can_values_t values;\n"
              "    uint32_t id;\n    uint8_t len;\n    uint8_t data[64];\n} can_vector_t;\n\n")
    out.write("static const can_vector_t can_vectors[] = {\n")
    for comment, msg, node, counter, vals, fid, length, data in cases:
        hexes = ", ".join("0x%02X" % b for b in data)
        out.write('    {"%s", (imuq_can_msg_t)%d, %d, %d,\n     %s,\n     0x%03XU, %d,\n     {%s}},\n'
                  % (comment, msg, node, counter, vals, fid, length, hexes))
    out.write("};\n\n#define CAN_VECTOR_COUNT (sizeof can_vectors / sizeof can_vectors[0])\n\n")
    out.write("#endif /* IMUQ_TEST_CAN_VECTORS_H */\n")


if __name__ == "__main__":
    main()
