"""The filter classes: thin wrappers that check shapes and hand C-contiguous float32 arrays
to the extension's C loop (imuq/_imuq.c)."""
import numpy as np

from . import _imuq
from ._imuq import ImuqError

FLAG_INITIALISED = _imuq.FLAG_INITIALISED
FLAG_GYRO_ONLY = _imuq.FLAG_GYRO_ONLY
FLAG_IMU_ONLY = _imuq.FLAG_IMU_ONLY
FLAG_REJECTED = _imuq.FLAG_REJECTED
FLAG_AT_REST = _imuq.FLAG_AT_REST
FLAG_BIAS_LEARNING = _imuq.FLAG_BIAS_LEARNING
FLAG_ACC_GATED = _imuq.FLAG_ACC_GATED
FLAG_MAG_REJECTED = _imuq.FLAG_MAG_REJECTED
FLAG_MAG_NEW_FIELD = _imuq.FLAG_MAG_NEW_FIELD

_FLAG_NAMES = [
    (FLAG_INITIALISED, "initialised"),
    (FLAG_GYRO_ONLY, "gyro_only"),
    (FLAG_IMU_ONLY, "imu_only"),
    (FLAG_REJECTED, "rejected"),
    (FLAG_AT_REST, "at_rest"),
    (FLAG_BIAS_LEARNING, "bias_learning"),
    (FLAG_ACC_GATED, "acc_gated"),
    (FLAG_MAG_REJECTED, "mag_rejected"),
    (FLAG_MAG_NEW_FIELD, "mag_new_field"),
]


def flag_names(flags):
    """The names of the bits set in one flags word (bits 4-8 exist in the robust filters only)."""
    return [name for bit, name in _FLAG_NAMES if int(flags) & bit]


def _short(cfg):
    """float32 values as their shortest decimal (0.03490658 rather than 0.034906584769...)."""
    return {k: float(str(np.float32(v))) if isinstance(v, float) else v for k, v in cfg.items()}


def _length_error(msg):
    err = ImuqError(msg)
    err.status, err.name, err.index = -7, "IMUQ_ERR_LENGTH", None
    return err


def _vec3_rows(x, what, n=None):
    a = np.ascontiguousarray(x, dtype=np.float32)
    if a.ndim != 2 or a.shape[1] != 3:
        raise _length_error(f"{what} must have shape (N, 3), not {np.shape(x)}")
    if n is not None and a.shape[0] != n:
        raise _length_error(f"{what} has {a.shape[0]} rows, gyr has {n}")
    return a


class _Filter:
    _kind = None

    def __init__(self, **config):
        self._c = _imuq.Filter(self._kind, **config)

    @classmethod
    def default_config(cls):
        """The library's default configuration (from its const default object), as a dict."""
        return _short(_imuq.default_config(cls._kind))

    @property
    def config(self):
        """The configuration in effect, as a dict (fixed variants: the rounded values)."""
        return _short(self._c.config())

    def update(self, gyr, acc, mag=None, dt=None):
        """One sample: gyr (3,) rad/s, acc (3,) m/s^2, mag (3,) or None (IMU update), dt s.

        Returns the flags word. Raises ImuqError (IMUQ_ERR_NOT_FINITE, IMUQ_ERR_RANGE) when
        the library rejects the sample; the state is then unchanged (except the rejection
        counter), so the caller may continue with the next sample."""
        if dt is None:
            raise TypeError("update() needs dt (seconds)")
        return self._c.update(gyr, acc, mag, float(dt))

    def update_batch(self, gyr, acc, mag=None, dt=None, errors="raise"):
        """N samples in one C loop: gyr, acc, mag (N, 3) (mag None: IMU updates), dt a scalar or
        an (N,) array, seconds.

        Returns (quat, flags): (N, 4) float32 estimates (w, x, y, z) after each sample and
        (N,) uint32 flags words. errors="raise" stops at the first rejected sample and raises
        ImuqError with .index set (the state then is that after sample index - 1, so the batch
        can be resumed from index + 1); errors="flag" runs on, marking rejected samples with
        FLAG_REJECTED (their estimate is the unchanged previous one)."""
        if dt is None:
            raise TypeError("update_batch() needs dt (seconds)")
        if errors not in ("raise", "flag"):
            raise ValueError("errors must be 'raise' or 'flag'")
        g = _vec3_rows(gyr, "gyr")
        n = g.shape[0]
        a = _vec3_rows(acc, "acc", n)
        m = None if mag is None else _vec3_rows(mag, "mag", n)
        d = np.asarray(dt, dtype=np.float32)
        if d.ndim == 0:
            each = False
            d = np.ascontiguousarray(d.reshape(1))
        elif d.shape == (n,):
            each = True
            d = np.ascontiguousarray(d)
        else:
            raise _length_error(f"dt must be a scalar or have shape ({n},), not {d.shape}")
        q = np.empty((n, 4), dtype=np.float32)
        flags = np.empty(n, dtype=np.uint32)
        done, status, index = self._c.update_batch(n, g, a, m, d, each, q, flags, errors == "raise")
        if status < 0 and errors == "raise":
            err = ImuqError(
                f"sample {index} rejected ({_imuq.status_name(status)}); {done} samples processed")
            err.status, err.name, err.index = status, _imuq.status_name(status), index
            raise err
        return q, flags

    def reset(self):
        """Forgets orientation, bias, references, flags and counters; keeps the config."""
        self._c.reset()

    @property
    def quat(self):
        """Current estimate (w, x, y, z), sensor -> earth, as a (4,) float64 array."""
        return np.array(self._c.quat())

    @property
    def flags(self):
        """The flags word of the last update (FLAG_* bits)."""
        return self._c.flags()

    @property
    def rejected(self):
        """Samples rejected since construction or reset."""
        return self._c.rejected()

    @property
    def bias(self):
        """Gyroscope bias estimate, rad/s, sensor frame, (3,) array."""
        return np.array(self._c.bias())

    @property
    def euler(self):
        """ZYX Euler angles (roll, pitch, yaw) of the estimate, rad."""
        from . import quat as _q
        return _q.to_euler(self.quat)

    def __repr__(self):
        return f"{type(self).__name__}({', '.join(f'{k}={v!r}' for k, v in self.config.items())})"


class MadgwickFilter(_Filter):
    """Madgwick gradient-descent filter, float32 (imuq_madgwick_*_f32).

    Keywords (defaults from imuq_madgwick_default_config_f32): beta rad/s, zeta rad/s^2,
    dt_max_s s, earth "enu"|"ned"|"nwu", start "first_sample"|"identity"."""
    _kind = _imuq.KIND_MADGWICK_F32


class MadgwickFilterFixed(_Filter):
    """Madgwick filter in integer-only fixed point (imuq_madgwick_*_q30): the same keywords in
    the same units (rounded to Q6.25 / UQ0.32); inputs converted as imuq-replay does (gyro
    Q6.25, acc and mag Q15.16, dt UQ0.32); quaternions returned as float32 of the Q1.30 state."""
    _kind = _imuq.KIND_MADGWICK_Q30


class RobustFilter(_Filter):
    """imuq's robust filter, float32 (imuq_robust_*_f32): rest detection and gyro bias, tilt
    from a low-passed accelerometer, gated taps, magnetic disturbance rejection.

    Keywords: every field of imuq_robust_config_f32_t by its C name (tau_acc_s, rest_gyr_rad_s,
    ...; see RobustFilter.default_config()), defaults from imuq_robust_default_config_f32."""
    _kind = _imuq.KIND_ROBUST_F32


class RobustFilterFixed(_Filter):
    """The robust filter in integer-only fixed point (imuq_robust_*_q30): the float keywords
    and units, rounded to the fixed formats; outputs as for MadgwickFilterFixed."""
    _kind = _imuq.KIND_ROBUST_Q30
