#!/usr/bin/env python3
"""Writes the small seed corpora of the fuzz targets (test/fuzz/corpus/<target>/).

The seeds are inputs in each target's own byte format (see the target's comment): they start
the fuzzer on valid, interesting paths (every message, every operation, the special float
values). Run from the top of the tree: python3 test/fuzz/make_seeds.py"""
import os
import struct


def phys(x):
    """fz_float tag >= 128: int16 * 2^-10."""
    return bytes([200]) + struct.pack('<h', int(max(-32767, min(32767, round(x * 1024)))))


def spec(k):
    """fz_float tag < 64: special value k (NaN, Inf, 0, denormal, ...)."""
    return bytes([k])


def raw(f):
    """fz_float tag 64..127: raw IEEE-754 bits."""
    return bytes([64]) + struct.pack('<f', f)


def write(target, seeds):
    d = os.path.join('test', 'fuzz', 'corpus', target)
    os.makedirs(d, exist_ok=True)
    for name, data in seeds.items():
        with open(os.path.join(d, name), 'wb') as f:
            f.write(data)


def quat_f32():
    unit = phys(0.5) * 4 + phys(0.1) + phys(-0.2) + phys(0.3) + phys(0.7) + phys(1.0)
    return {
        'unit_ops': b''.join(bytes([op]) + unit for op in range(6)),
        'specials': b''.join(bytes([op]) + b''.join(spec(k) for k in range(20)) for op in range(6)),
        'huge_tiny': b''.join(bytes([op]) + raw(3e38) + raw(-3e38) + raw(1e-40) + raw(1e-45) +
                              raw(2e19) + raw(-1e-30) + raw(1.0) + raw(0.0) + raw(5e18)
                              for op in range(6)),
        'antiparallel': bytes([5]) + phys(1) + phys(0) + phys(0) + phys(-1) + phys(0) + phys(0),
    }


def can_values(q=(1, 0, 0, 0), e=(0.1, -0.2, 0.3), g=(0.5, -1, 2), a=(0, 0, 9.81)):
    b = b''.join(phys(x) for x in q + e + g + a)
    return b + struct.pack('<IIIII', 5, 3, 1, 1234, 1000000)


def can():
    seeds = {}
    # Default base, 11-bit, every node; encode then decode every message for nodes 0 and 7.
    enc = b''
    for node in (0, 7):
        for msg in range(6):
            enc += bytes([1]) + can_values((0.7071, 0.7071, 0, 0)) + bytes([msg, node, 3]) + b'\0\0'
    seeds['encode_all'] = bytes([0]) + enc
    flips = b''.join(bytes([2]) + can_values() + bytes([msg, 1, 5]) + struct.pack('<H', 13 * msg)
                     for msg in range(1, 6))
    seeds['flips'] = bytes([0]) + flips
    seeds['specials'] = bytes([0, 1]) + b''.join(spec(k) for k in range(13)) + b'\0' * 20 + bytes([4, 2, 0, 0])
    # Raw frames: valid IDs, right lengths, CRC fixed (flag 8), and some wrong lengths.
    rawf = b''
    for k in (0, 8, 16, 24, 32, 40, 5, 13):
        rawf += bytes([0, k, 8]) + bytes(range(1, 65))
        rawf += bytes([0, k, 4 | 8, 9]) + bytes(range(9))
        rawf += bytes([0, k, 2 | 4, 200]) + bytes(64)
    seeds['raw'] = bytes([0]) + rawf
    seeds['extended'] = bytes([3]) + struct.pack('<I', 0x18FF0000) + enc
    seeds['tx'] = bytes([0, 3]) + can_values() + bytes([7, 25, 0, 0, 3]) + bytes([1, 2, 2, 2, 4, 1])
    return seeds


def sample(op, g, a, m, dt):
    b = bytes([op]) + b''.join(phys(x) for x in g) + b''.join(phys(x) for x in a)
    if op & 0x10:
        b += b''.join(phys(x) for x in m)
    return b + raw(dt)


def filter_f32(cfg_byte=0):
    """Seeds for the float filter targets: op & 0x10 selects MARG, op % 16 >= 3 updates."""
    rest = b''.join(sample(0x13, (0.01, -0.02, 0.0), (0.1, 0.2, 9.81), (20, 3, -40), 0.01)
                    for _ in range(50))
    turn = b''.join(sample(0x13 if i % 2 else 0x03, (0.5, -1.0, 2.0), (1.0, 2.0, 9.5),
                           (15, 10, -40), 0.005) for i in range(50))
    bad = b''.join(sample(0x13, (0, 0, 0), tuple([0] * 3), (0, 0, 0), 0.01) +
                   sample(0x13, (1, 1, 1), (0, 0, 9.8), (0, 0, 9.8), 0.01) +
                   bytes([0x13]) + spec(k) * 9 + spec(k) for k in range(20))
    misc = bytes([0x01]) + phys(0.5) * 4 + bytes([0x02]) + phys(0) * 2 + phys(9.8) + phys(9.8) + \
        bytes([0x00]) + rest[:200]
    return {'rest': bytes([cfg_byte]) + rest, 'turn': bytes([cfg_byte]) + turn,
            'bad': bytes([cfg_byte]) + bad, 'misc': bytes([cfg_byte]) + misc,
            'identity_start': bytes([cfg_byte | 0x20]) + turn}


def candump():
    lines = ['(1700000000.000000) vcan0 123#E803F0FFD00730F8', '(1.5) can0 7FF#',
             '(0000000001.000001) vcan0 12345678#00112233', '(1700000000.123456) vcan0 150##1' + '00' * 64,
             '(1700000000.123456) vcan0 150##0' + 'AB' * 12, '(1.000000) vcan0 123#R',
             '(1.000000) vcan0 800#00', '(1.000000) vcan0 123#0011223344556677889',
             '(99999999999999999999.999999) x 000#00\n']
    return {'line%d' % i: bytes([16, 63]) + l.encode() for i, l in enumerate(lines)}


def imu_csv():
    hdr = 't,gx,gy,gz,ax,ay,az,mx,my,mz,qw,qx,qy,qz,moving\n'
    rows = ''.join('%g,0.01,-0.02,0.03,0.1,0.2,9.81,20,3,-40,1,0,0,0,%d\n' % (i * 0.01, i % 2)
                   for i in range(5))
    return {'full': (hdr + rows).encode(),
            'minimal': b't,gx,gy,gz,ax,ay,az\n0,0,0,0,0,0,9.8\n0.01,nan,inf,-inf,1e400,0,0\n',
            'crlf_blank': b'az,ay,ax,gz,gy,gx,t,extra\r\n\r\n1,2,3,4,5,6,7,x\r\n',
            'bad': b't,gx,gy,gz,ax,ay,az\n0,0,0\n',
            'dup': b't,t,gx\n', 'missing': b't,gx,ay,mx\n1,2,3,4\n', 'empty': b''}


def filter_q30():
    """Raw-count samples: op % 16 >= 5 is a raw update, op & 0x10 MARG, op & 0x20 a u32 dt."""
    def raw_sample(op, g, a, m, dt_us):
        b = bytes([op])
        for i in range(3):
            b += struct.pack('<hhh', g[i], a[i], m[i])
        return b + (struct.pack('<I', dt_us) if op & 0x20 else struct.pack('<H', dt_us))
    rest = b''.join(raw_sample(0x15, (3, -2, 1), (100, 200, 16384), (300, 50, -600), 5000)
                    for _ in range(60))
    turn = b''.join(raw_sample(0x05 if i % 3 else 0x15, (500, -900, 1500), (2000, 3000, 15000),
                               (250, 150, -600), 2500) for i in range(60))
    edge = b''.join(raw_sample(0x35, (32767, -32768, 0), (0, 0, 0), (-32768, -32768, -32768), d)
                    for d in (0, 1, 999999, 1000000, 0xFFFFFFFF))
    return {'rest': bytes([0]) + rest, 'turn': bytes([0]) + turn, 'edge': bytes([0]) + edge,
            'qformat': bytes([0]) + bytes([3]) + bytes([0]) * 9 + bytes([1]) + struct.pack('<I', 42949673) +
            bytes([2]) + bytes([0]) * 4}


def convert_f32():
    q = phys(0.5) + phys(-0.5) + phys(0.5) + phys(0.5)
    rest = phys(0.1) * 9 + phys(0.3) + q + phys(0.7) * 4
    return {
        'ops': b''.join(bytes([op]) + q + rest + bytes([1]) for op in range(5)),
        'specials': b''.join(bytes([op]) + b''.join(spec(k) for k in range(20)) for op in range(5)),
        'gimbal': bytes([2]) + phys(0.7071) + phys(0) + phys(0.7071) + phys(0) + phys(0.1) + phys(1.5707) + phys(0.2),
        'antipodal': bytes([4]) + phys(1) + phys(0) * 3 + phys(-1) + phys(0) * 3 + phys(0.5),
    }


def quat_q30():
    def i32(v):
        return bytes([64]) + struct.pack('<i', v)
    one = 1 << 30
    q = i32(one // 2) * 4
    v = i32(1 << 20) + i32(-(1 << 21)) + i32(1 << 19)
    rest = q + v + struct.pack('<I', 21474836) + i32(1 << 24) * 3 + i32(1 << 28) * 4 + v + v
    edges = b''.join(bytes([k * 4]) for k in range(12)) * 4
    return {'ops': b''.join(bytes([op]) + rest for op in range(4)),
            'edges': b''.join(bytes([op]) + edges for op in range(4)),
            'antiparallel': bytes([3]) + q + q + i32(one // 2) + i32(one) + i32(0) * 2 + i32(-one) + i32(0) * 2}


def dualquat_f32():
    dq = phys(0.7071) + phys(0) + phys(0.7071) + phys(0) + phys(0) + phys(0.5) + phys(-0.25) + phys(1.0)
    vec = phys(1) + phys(2) + phys(3)
    return {'ops': b''.join(bytes([op]) + dq + vec + dq + phys(0.3) + dq + phys(0.5) for op in range(4)),
            'specials': b''.join(bytes([op]) + b''.join(spec(k) for k in range(20)) * 2 for op in range(4)),
            'dlb': bytes([3, 3]) + phys(0.5) + (dq + phys(0.3)) * 4,
            'pure_translation': bytes([2]) + phys(1) + phys(0) * 3 + phys(0) + phys(1) + phys(2) + phys(3)}


def robust_q30():
    def i32(v):
        return bytes([64]) + struct.pack('<i', int(v))
    def sample(op, g, a, m):
        return bytes([op]) + b''.join(i32(x * 2 ** 25) for x in g) + \
            b''.join(i32(x * 65536) for x in a) + b''.join(i32(x * 65536) for x in m) + \
            bytes([1]) + struct.pack('<I', 21474836)
    rest = b''.join(sample(0x14, (0.01, -0.02, 0), (0.1, 0.2, 9.81), (20, 3, -40)) for _ in range(40))
    turn = b''.join(sample(0x13 if i % 2 else 0x14, (0.5, -1, 2), (1, 2, 9.5), (15, 10, -40)) for i in range(40))
    return {'rest': bytes([0]) + rest, 'turn': bytes([0]) + turn,
            'misc': bytes([0]) + bytes([1, 0]) + rest[:300]}


def fixed_conv():
    specials = b''.join(spec(k) + bytes([k * 3]) + struct.pack('<I', (k * 0x10000001) & 0xFFFFFFFF) + spec(k) * 3
                        for k in range(20))
    values = b''.join(raw(v) + bytes([f]) + struct.pack('<i', -v_i) + phys(0.5) * 3
                      for v, f, v_i in ((1.9999999, 30, 1), (-2.0, 30, 2), (32767.99, 16, 3),
                                        (0.999999, 32, 4), (4.0, 29, 5), (1e-10, 62, 6)))
    return {'specials': specials, 'values': values}


if __name__ == '__main__':
    write('fixed_conv', fixed_conv())
    write('robust_q30', robust_q30())
    write('dualquat_f32', dualquat_f32())
    write('quat_q30', quat_q30())
    write('convert_f32', convert_f32())
    write('madgwick_q30', filter_q30())
    write('candump', candump())
    write('imu_csv', imu_csv())
    write('madgwick_f32', filter_f32())
    write('robust_f32', filter_f32())
    write('quat_f32', quat_f32())
    write('can', can())
