"""imuq.quat helpers against scipy's Rotation (scalar-last there, scalar-first here), over
many random rotations with a fixed seed; broadcasting; the bad-input answers."""
import math

import numpy as np
import pytest

Rotation = pytest.importorskip("scipy.spatial.transform").Rotation
Slerp = pytest.importorskip("scipy.spatial.transform").Slerp

import imuq
from imuq import ImuqError
from imuq import quat as Q

RNG = np.random.default_rng(18)
N = 2000
TOL = 5e-6  # float32 helpers against float64 references


def to_scipy(q):
    return Rotation.from_quat(np.asarray(q, dtype=np.float64)[..., [1, 2, 3, 0]])


def from_scipy(r):
    return r.as_quat()[..., [3, 0, 1, 2]]


def same_rotation(a, b, tol=TOL):
    """q and -q are the same rotation: |<a, b>| = 1."""
    d = np.abs(np.sum(np.asarray(a, np.float64) * np.asarray(b, np.float64), axis=-1))
    assert np.all(1.0 - d < tol), float(np.max(1.0 - d))


@pytest.fixture(scope="module")
def qa():
    return from_scipy(Rotation.random(N, random_state=1)).astype(np.float32)


@pytest.fixture(scope="module")
def qb():
    return from_scipy(Rotation.random(N, random_state=2)).astype(np.float32)


def test_multiply_MatchesScipyComposition(qa, qb):
    same_rotation(Q.multiply(qa, qb), from_scipy(to_scipy(qa) * to_scipy(qb)))


def test_rotate_MatchesScipyApply(qa):
    v = RNG.standard_normal((N, 3)).astype(np.float32)
    assert np.allclose(Q.rotate(qa, v), to_scipy(qa).apply(v), atol=2e-5)
    assert np.allclose(Q.rotate_inverse(qa, v), to_scipy(qa).inv().apply(v), atol=2e-5)


def test_to_matrix_MatchesScipy(qa):
    assert np.allclose(Q.to_matrix(qa), to_scipy(qa).as_matrix(), atol=2e-6)


def test_from_matrix_MatchesScipy(qa):
    m = to_scipy(qa).as_matrix().astype(np.float32)
    same_rotation(Q.from_matrix(m), qa)


def test_euler_MatchesScipyIntrinsicZYX(qa):
    e = Q.to_euler(qa)  # roll, pitch, yaw
    ref = to_scipy(qa).as_euler("ZYX")  # yaw, pitch, roll
    assert np.allclose(e[:, 1], ref[:, 1], atol=2e-5)
    same_rotation(Q.from_euler(e), qa, tol=1e-5)
    same_rotation(Q.from_euler(ref[:, ::-1].astype(np.float32)), qa)


def test_slerp_MatchesScipySlerp(qa, qb):
    t = RNG.random(N).astype(np.float32)
    ours = Q.slerp(qa, qb, t)
    for k in range(0, N, 50):
        s = Slerp([0.0, 1.0], to_scipy(np.stack([qa[k], qb[k]])))
        same_rotation(ours[k], from_scipy(s([float(t[k])]))[0], tol=2e-5)
    same_rotation(Q.nlerp(qa, qb, 0.0), qa)
    same_rotation(Q.nlerp(qa, qb, 1.0), qb)


def test_conjugate_and_inverse_UndoTheRotation(qa):
    ident = np.array([1.0, 0, 0, 0])
    same_rotation(Q.multiply(qa, Q.conjugate(qa)), np.broadcast_to(ident, qa.shape))
    assert np.allclose(Q.inverse(2.0 * qa), Q.conjugate(qa) / 2.0, atol=1e-6)
    assert np.allclose(np.linalg.norm(Q.normalize(3.0 * qa), axis=-1), 1.0, atol=1e-6)


def test_helpers_Broadcast():
    q = from_scipy(Rotation.random(5, random_state=3)).astype(np.float32)
    v = RNG.standard_normal((7, 1, 3))
    assert Q.rotate(q, v).shape == (7, 5, 3)
    assert Q.rotate(q[0], [1.0, 0.0, 0.0]).shape == (3,)
    assert Q.to_matrix(q.reshape(5, 1, 4)).shape == (5, 1, 3, 3)
    assert Q.slerp(q, q[0], 0.5).shape == (5, 4)


def test_badInput_GivesTheDocumentedFallbackOrRaises():
    zero = np.zeros(4)
    assert np.array_equal(Q.normalize(zero), [1, 0, 0, 0])
    e = pytest.raises(ImuqError, Q.normalize, [zero, [1, 0, 0, 0]], strict=True).value
    assert e.name == "IMUQ_ERR_DEGENERATE" and e.index == 0
    e = pytest.raises(ImuqError, Q.to_euler, [[1, 0, 0, 0], [math.nan, 0, 0, 0]], strict=True).value
    assert e.name == "IMUQ_ERR_NOT_FINITE" and e.index == 1
    assert np.array_equal(Q.from_matrix(np.zeros((3, 3)), strict=True), [1, 0, 0, 0])  # documented
    assert pytest.raises(ImuqError, Q.from_matrix, np.full((3, 3), math.nan), strict=True).value.name == "IMUQ_ERR_NOT_FINITE"
    assert pytest.raises(ImuqError, Q.slerp, [1, 0, 0, 0], [1, 0, 0, 0], math.nan, strict=True).value.name == "IMUQ_ERR_NOT_FINITE"
    assert pytest.raises(ImuqError, Q.from_euler, [math.inf, 0, 0], strict=True).value.name == "IMUQ_ERR_NOT_FINITE"
    assert pytest.raises(ImuqError, Q.inverse, zero, strict=True).value.name == "IMUQ_ERR_DEGENERATE"
    for bad in (lambda: Q.multiply(np.zeros(3), np.zeros(4)), lambda: Q.rotate(np.zeros(4), np.zeros(4)),
                lambda: Q.from_matrix(np.zeros((3, 4))), lambda: Q.rotate(np.zeros((2, 4)), np.zeros((3, 3)))):
        with pytest.raises((ImuqError, ValueError)) as e:
            bad()
        if isinstance(e.value, ImuqError):
            assert e.value.name == "IMUQ_ERR_LENGTH"


def test_gimbal_lock_IsNotAnError():
    q = Q.from_euler([0.3, math.pi / 2, 0.1])
    e = Q.to_euler(q, strict=True)
    assert abs(e[1] - math.pi / 2) < 1e-6
