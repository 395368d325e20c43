"""Filter API behaviour: configuration from the C defaults, update vs update_batch, resuming
after a rejected sample, every error path (shapes, NaN samples, bad dt, bad config)."""
import math

import numpy as np
import pytest

import imuq
from imuq import ImuqError

ALL = [imuq.MadgwickFilter, imuq.MadgwickFilterFixed, imuq.RobustFilter, imuq.RobustFilterFixed]
N = 400


def motion(n=N, seed=1):
    """A slow rotation about a tilted axis, with noise: gyr, acc, mag, dt."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) * 0.01
    w = np.stack([0.3 * np.sin(t), 0.2 * np.cos(0.7 * t), 0.5 + 0 * t], axis=1)
    gyr = w + 0.01 * rng.standard_normal((n, 3))
    acc = np.array([0.3, -0.2, 9.8]) + 0.05 * rng.standard_normal((n, 3))
    mag = np.array([18.0, 2.0, -40.0]) + 0.2 * rng.standard_normal((n, 3))
    return gyr, acc, mag, 0.01


def expect(status_name, fn, *args, **kw):
    with pytest.raises(ImuqError) as e:
        fn(*args, **kw)
    assert e.value.name == status_name, str(e.value)
    return e.value


@pytest.mark.parametrize("cls", ALL)
def test_defaults_AreTheLibraryDefaultObject(cls):
    cfg = cls.default_config()
    assert cfg == cls().config
    assert cfg["earth"] == "enu"


def test_robust_defaults_MatchTheCHeaderTable():
    # docs in robust_f32.h: tau_acc 3 s, tau_heading 10 s, dt_max 0.5 s, bias_max 2 deg/s
    cfg = imuq.RobustFilter.default_config()
    assert cfg["tau_acc_s"] == 3.0 and cfg["tau_heading_s"] == 10.0 and cfg["dt_max_s"] == 0.5
    assert cfg["bias_max_rad_s"] == pytest.approx(math.radians(2.0), rel=1e-6)


@pytest.mark.parametrize("cls", ALL)
def test_keyword_ChangesTheConfig(cls):
    key = "beta" if "Madgwick" in cls.__name__ else "tau_acc_s"
    f = cls(**{key: 0.5 if key == "beta" else 2.0}, earth="ned")
    assert f.config[key] == (0.5 if key == "beta" else 2.0)
    assert f.config["earth"] == "ned"


@pytest.mark.parametrize("cls", ALL)
@pytest.mark.parametrize("with_mag", [True, False])
def test_update_batch_EqualsPerSampleUpdates(cls, with_mag):
    g, a, m, dt = motion()
    q, fl = cls().update_batch(g, a, m if with_mag else None, dt=dt)
    assert q.shape == (N, 4) and q.dtype == np.float32 and fl.shape == (N,) and fl.dtype == np.uint32
    f = cls()
    for k in range(N):
        flags = f.update(g[k], a[k], m[k] if with_mag else None, dt)
        assert flags == fl[k]
        assert np.array_equal(f.quat.astype(np.float32), q[k])
    assert np.allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-5)


@pytest.mark.parametrize("cls", ALL)
def test_earth_frames_PutGravityUpOrDown(cls):
    # at rest, tilted: the estimate must rotate the sensor's "up" (the acc direction) to up
    g, a, m = np.zeros((N, 3)), np.tile([0.3, -0.2, 9.8], (N, 1)), np.tile([18.0, 2.0, -40.0], (N, 1))
    dt = 0.01
    up_s = a[0] / np.linalg.norm(a[0])
    q_enu, _ = cls(earth="enu").update_batch(g, a, m, dt=dt)
    q_ned, _ = cls(earth="ned").update_batch(g, a, m, dt=dt)
    assert np.allclose(imuq.quat.rotate(q_enu[-1], up_s), [0, 0, 1], atol=0.02)
    assert np.allclose(imuq.quat.rotate(q_ned[-1], up_s), [0, 0, -1], atol=0.02)


@pytest.mark.parametrize("cls", ALL)
def test_dt_array_EqualsScalarDt(cls):
    g, a, m, dt = motion()
    q1, f1 = cls().update_batch(g, a, m, dt=dt)
    q2, f2 = cls().update_batch(g, a, m, dt=np.full(N, dt))
    assert np.array_equal(q1, q2) and np.array_equal(f1, f2)


@pytest.mark.parametrize("cls", ALL)
def test_reset_ForgetsTheState(cls):
    g, a, m, dt = motion()
    f = cls()
    q1, _ = f.update_batch(g, a, m, dt=dt)
    f.reset()
    assert f.flags == 0 and np.allclose(f.quat, [1, 0, 0, 0])
    q2, _ = f.update_batch(g, a, m, dt=dt)
    assert np.array_equal(q1, q2)


@pytest.mark.parametrize("cls", [imuq.RobustFilter, imuq.RobustFilterFixed])
def test_robust_AtRest_LearnsBiasAndFlagsRest(cls):
    n = 600
    g = np.tile([0.01, -0.005, 0.002], (n, 1))
    a = np.tile([0.0, 0.0, 9.81], (n, 1))
    f = cls()
    q, fl = f.update_batch(g, a, None, dt=0.01)
    assert fl[-1] & imuq.FLAG_AT_REST and "at_rest" in imuq.flag_names(fl[-1])
    assert np.linalg.norm(f.bias - g[0]) < 0.5 * np.linalg.norm(g[0])  # bias learnt towards g


# ---- error paths ------------------------------------------------------------------------
@pytest.mark.parametrize("cls", ALL)
def test_update_NanSample_RaisesNotFiniteAndKeepsState(cls):
    g, a, m, dt = motion()
    f = cls()
    f.update_batch(g[:50], a[:50], m[:50], dt=dt)
    q0 = f.quat
    for bad in ([math.nan, 0, 0], [0, math.inf, 0]):
        e = expect("IMUQ_ERR_NOT_FINITE", f.update, bad, a[50], m[50], dt)
        assert e.status < 0 and e.index is None
        expect("IMUQ_ERR_NOT_FINITE", f.update, g[50], bad, m[50], dt)
        expect("IMUQ_ERR_NOT_FINITE", f.update, g[50], a[50], bad, dt)
    expect("IMUQ_ERR_NOT_FINITE", f.update, g[50], a[50], m[50], math.nan)
    assert np.array_equal(f.quat, q0)
    assert f.rejected == 7
    assert f.flags & imuq.FLAG_REJECTED


@pytest.mark.parametrize("cls", ALL)
@pytest.mark.parametrize("dt", [0.0, -0.01, 0.75])
def test_update_BadDt_RaisesRange(cls, dt):
    g, a, m, _ = motion()
    expect("IMUQ_ERR_RANGE", cls().update, g[0], a[0], m[0], dt)


@pytest.mark.parametrize("cls", ALL)
def test_update_batch_NanRow_RaisesAtItsIndexAndCanResume(cls):
    g, a, m, dt = motion()
    a = a.copy()
    a[123, 1] = math.nan
    f = cls()
    e = expect("IMUQ_ERR_NOT_FINITE", f.update_batch, g, a, m, dt=dt)
    assert e.index == 123
    q_rest, _ = f.update_batch(g[124:], a[124:], m[124:], dt=dt)
    q_flag, fl = cls().update_batch(g, a, m, dt=dt, errors="flag")
    assert fl[123] & imuq.FLAG_REJECTED and not fl[124] & imuq.FLAG_REJECTED
    assert np.array_equal(q_flag[123], q_flag[122])
    assert np.array_equal(q_flag[124:], q_rest)


@pytest.mark.parametrize("cls", ALL)
def test_update_batch_WrongShapes_RaiseLength(cls):
    g, a, m, dt = motion()
    f = cls()
    expect("IMUQ_ERR_LENGTH", f.update_batch, g[:, :2], a, m, dt=dt)
    expect("IMUQ_ERR_LENGTH", f.update_batch, g, a[:-1], m, dt=dt)
    expect("IMUQ_ERR_LENGTH", f.update_batch, g, a, m[:-1], dt=dt)
    expect("IMUQ_ERR_LENGTH", f.update_batch, g.ravel(), a, m, dt=dt)
    expect("IMUQ_ERR_LENGTH", f.update_batch, g, a, m, dt=np.full(N - 1, dt))
    expect("IMUQ_ERR_LENGTH", f.update, g[0][:2], a[0], m[0], dt)
    expect("IMUQ_ERR_LENGTH", f.update, g[0], list(a[0]) + [1.0], None, dt)
    with pytest.raises(TypeError):
        f.update("abc", a[0], None, dt)
    with pytest.raises(TypeError):
        f.update(g[0], a[0])
    with pytest.raises(TypeError):
        f.update_batch(g, a, m)
    with pytest.raises(ValueError):
        f.update_batch(g, a, m, dt=dt, errors="ignore")


def test_update_batch_Empty_ReturnsEmptyArrays():
    q, fl = imuq.RobustFilter().update_batch(np.zeros((0, 3)), np.zeros((0, 3)), dt=0.01)
    assert q.shape == (0, 4) and fl.shape == (0,)


@pytest.mark.parametrize("cls", ALL)
def test_config_BadValues_RaiseConfig(cls):
    key = "beta" if "Madgwick" in cls.__name__ else "tau_acc_s"
    for v in (-1.0, math.nan, math.inf, 1e30):
        expect("IMUQ_ERR_CONFIG", cls, **{key: v})
    for v in ("fast", True, None):
        expect("IMUQ_ERR_CONFIG", cls, **{key: v})
    expect("IMUQ_ERR_CONFIG", cls, earth="up")
    expect("IMUQ_ERR_CONFIG", cls, earth=1)
    expect("IMUQ_ERR_CONFIG", cls, dt_max_s=0.0)
    with pytest.raises(TypeError):
        cls(no_such_field=1.0)


def test_madgwick_start_AcceptsTheTwoModes():
    assert imuq.MadgwickFilter(start="identity").config["start"] == "identity"
    expect("IMUQ_ERR_CONFIG", imuq.MadgwickFilter, start="later")
    with pytest.raises(TypeError):
        imuq.RobustFilter(start="identity")  # the robust filter has no start mode


def test_ImuqError_IsAValueError():
    assert issubclass(ImuqError, ValueError)


def test_extension_Guards_RefuseBadInternalCalls():
    # the private layer checks what the Python layer normally guarantees
    from imuq import _imuq
    with pytest.raises(ValueError):
        _imuq.Filter(99)
    with pytest.raises(ValueError):
        _imuq.default_config(-1)
    with pytest.raises(ValueError):
        _imuq.quat_op(99, 1, np.zeros(4, np.float32), np.zeros(4, np.float32))
    f = _imuq.Filter(_imuq.KIND_ROBUST_F32)
    small = np.zeros(2, np.float32)
    ok3 = np.zeros((4, 3), np.float32)
    e = expect("IMUQ_ERR_LENGTH", f.update_batch, 4, small, ok3, None, np.ones(1, np.float32), False,
               np.zeros((4, 4), np.float32), np.zeros(4, np.uint32), True)
    assert "gyr" in str(e)
    expect("IMUQ_ERR_LENGTH", f.update_batch, 4, ok3, ok3, None, np.ones(1, np.float32), False,
           np.zeros((3, 4), np.float32), np.zeros(4, np.uint32), True)
    expect("IMUQ_ERR_LENGTH", f.update_batch, -1, ok3, ok3, None, np.ones(1, np.float32), False,
           np.zeros((4, 4), np.float32), np.zeros(4, np.uint32), True)
    with pytest.raises((TypeError, BufferError, ValueError)):  # read-only output buffer
        ro = np.zeros((4, 4), np.float32)
        ro.flags.writeable = False
        f.update_batch(4, ok3, ok3, None, np.ones(1, np.float32), False, ro, np.zeros(4, np.uint32), True)
