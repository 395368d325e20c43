"""imuq from Python: the imuq C library's orientation filters, quaternion helpers and CAN codec.

Conventions (as in the C library): quaternions are (w, x, y, z), Hamilton product, and map
sensor to earth (v_E = q v_S q*); the earth frame is "enu" (default), "ned" or "nwu".
Gyroscope in rad/s, accelerometer in m/s^2, magnetometer in any unit, dt in seconds.

    >>> import numpy as np, imuq
    >>> f = imuq.RobustFilter(earth="enu", tau_acc_s=2.0)
    >>> q, flags = f.update_batch(gyr, acc, mag, dt=1 / 286)   # (N, 4) float32, (N,) uint32

Errors are imuq.ImuqError (a ValueError) with .name, the library's status name.
"""
from ._imuq import ImuqError
from ._filters import (
    FLAG_ACC_GATED,
    FLAG_AT_REST,
    FLAG_BIAS_LEARNING,
    FLAG_GYRO_ONLY,
    FLAG_IMU_ONLY,
    FLAG_INITIALISED,
    FLAG_MAG_NEW_FIELD,
    FLAG_MAG_REJECTED,
    FLAG_REJECTED,
    MadgwickFilter,
    MadgwickFilterFixed,
    RobustFilter,
    RobustFilterFixed,
    flag_names,
)
from . import can, quat

__version__ = "0.1.0"

__all__ = [
    "ImuqError",
    "MadgwickFilter",
    "MadgwickFilterFixed",
    "RobustFilter",
    "RobustFilterFixed",
    "flag_names",
    "quat",
    "can",
    "FLAG_INITIALISED",
    "FLAG_GYRO_ONLY",
    "FLAG_IMU_ONLY",
    "FLAG_REJECTED",
    "FLAG_AT_REST",
    "FLAG_BIAS_LEARNING",
    "FLAG_ACC_GATED",
    "FLAG_MAG_REJECTED",
    "FLAG_MAG_NEW_FIELD",
]
