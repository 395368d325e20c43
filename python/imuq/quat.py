"""Vectorised quaternion helpers over numpy arrays, computed by the C library in float32.

Quaternions are (..., 4) arrays (w, x, y, z), Hamilton product, unit for rotations; vectors
(..., 3); matrices (..., 3, 3) row-major, v' = M v; Euler angles (..., 3) = (roll, pitch, yaw),
ZYX (R = Rz(yaw) Ry(pitch) Rx(roll)), rad. Leading dimensions broadcast like numpy's.
Results are float32. A bad input (NaN/Inf, a zero quaternion) gives the library's documented
fallback value, or ImuqError with .name and .index (flat index of the first bad item) when
strict=True.
"""
import numpy as np

from . import _imuq
from ._imuq import ImuqError


def _prep(arrays, sizes):
    arrs = []
    for x, s in zip(arrays, sizes):
        a = np.asarray(x, dtype=np.float32)
        tail = (s,) if s != 9 else (3, 3)
        if s == 1:
            tail = ()
        if a.shape[a.ndim - len(tail):] != tail or a.ndim < len(tail):
            err = ImuqError(f"expected shape (..., {', '.join(map(str, tail))}), got {a.shape}")
            err.status, err.name, err.index = -7, "IMUQ_ERR_LENGTH", None
            raise err
        arrs.append(a)
    lead = np.broadcast_shapes(*[a.shape[: a.ndim - (0 if s == 1 else (2 if s == 9 else 1))]
                                 for a, s in zip(arrs, sizes)])
    out = []
    for a, s in zip(arrs, sizes):
        tail = () if s == 1 else ((3, 3) if s == 9 else (s,))
        out.append(np.ascontiguousarray(np.broadcast_to(a, lead + tail)).reshape(-1, s))
    return lead, out


def _run(op, out_size, ins, sizes, strict):
    lead, flat = _prep(ins, sizes)
    n = int(np.prod(lead, dtype=np.int64)) if lead else 1
    out = np.empty((n, out_size), dtype=np.float32)
    status, index = _imuq.quat_op(op, n, out, *flat)
    if strict and status < 0:
        err = ImuqError(f"item {index}: {_imuq.status_name(status)}")
        err.status, err.name, err.index = status, _imuq.status_name(status), index
        raise err
    tail = (3, 3) if out_size == 9 else (out_size,)
    return out.reshape(lead + tail)


def multiply(a, b):
    """Hamilton product a (x) b (apply b first, then a)."""
    return _run(_imuq.OP_MUL, 4, [a, b], [4, 4], False)


def conjugate(q):
    """(w, -x, -y, -z)."""
    return _run(_imuq.OP_CONJ, 4, [q], [4], False)


def normalize(q, strict=False):
    """q / |q|; zero or non-finite q gives the identity (IMUQ_ERR_DEGENERATE / _NOT_FINITE)."""
    return _run(_imuq.OP_NORMALIZE, 4, [q], [4], strict)


def inverse(q, strict=False):
    """q* / |q|^2; zero or non-finite q gives the identity."""
    return _run(_imuq.OP_INVERSE, 4, [q], [4], strict)


def rotate(q, v):
    """q v q*: v from the sensor frame to the earth frame (q unit)."""
    return _run(_imuq.OP_ROTATE, 3, [q, v], [4, 3], False)


def rotate_inverse(q, v):
    """q* v q: v from the earth frame to the sensor frame."""
    return _run(_imuq.OP_ROTATE_INV, 3, [q, v], [4, 3], False)


def to_matrix(q):
    """(..., 3, 3) rotation matrices (q normalised first; zero/NaN q: identity)."""
    return _run(_imuq.OP_TO_MATRIX, 9, [q], [4], False)


def from_matrix(m, strict=False):
    """Unit quaternions (w >= 0) of rotation matrices (..., 3, 3)."""
    return _run(_imuq.OP_FROM_MATRIX, 4, [m], [9], strict)


def to_euler(q, strict=False):
    """(roll, pitch, yaw) ZYX, rad; at gimbal lock roll = 0 (see the C header)."""
    return _run(_imuq.OP_TO_EULER, 3, [q], [4], strict)


def from_euler(e, strict=False):
    """Unit quaternions of ZYX Euler angles (roll, pitch, yaw), rad."""
    return _run(_imuq.OP_FROM_EULER, 4, [e], [3], strict)


def slerp(a, b, t, strict=False):
    """Spherical linear interpolation on the shortest path; t broadcasts (0: a, 1: b)."""
    return _run(_imuq.OP_SLERP, 4, [a, b, t], [4, 4, 1], strict)


def nlerp(a, b, t, strict=False):
    """Normalised linear interpolation on the shortest path."""
    return _run(_imuq.OP_NLERP, 4, [a, b, t], [4, 4, 1], strict)
