# Type stubs of the imuq package (units in the docstrings of imuq/_filters.py).
from typing import Any, Dict, List, Literal, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import can as can
from . import quat as quat

__version__: str

EarthFrame = Literal["enu", "ned", "nwu"]
ArrayLike = npt.ArrayLike

class ImuqError(ValueError):
    status: int  # the library's imuq_status_t (negative)
    name: str  # e.g. "IMUQ_ERR_NOT_FINITE"
    index: Optional[int]  # the sample / item index, when the error belongs to one

FLAG_INITIALISED: int
FLAG_GYRO_ONLY: int
FLAG_IMU_ONLY: int
FLAG_REJECTED: int
FLAG_AT_REST: int
FLAG_BIAS_LEARNING: int
FLAG_ACC_GATED: int
FLAG_MAG_REJECTED: int
FLAG_MAG_NEW_FIELD: int

def flag_names(flags: int) -> List[str]: ...

class _Filter:
    def __init__(self, **config: Any) -> None: ...
    @classmethod
    def default_config(cls) -> Dict[str, Union[float, str]]: ...
    @property
    def config(self) -> Dict[str, Union[float, str]]: ...
    def update(self, gyr: ArrayLike, acc: ArrayLike, mag: Optional[ArrayLike] = ...,
               dt: Optional[float] = ...) -> int: ...
    def update_batch(self, gyr: ArrayLike, acc: ArrayLike, mag: Optional[ArrayLike] = ...,
                     dt: Union[float, ArrayLike, None] = ...,
                     errors: Literal["raise", "flag"] = ...
                     ) -> Tuple[npt.NDArray[np.float32], npt.NDArray[np.uint32]]: ...
    def reset(self) -> None: ...
    @property
    def quat(self) -> npt.NDArray[np.float64]: ...
    @property
    def flags(self) -> int: ...
    @property
    def rejected(self) -> int: ...
    @property
    def bias(self) -> npt.NDArray[np.float64]: ...
    @property
    def euler(self) -> npt.NDArray[np.float32]: ...

class MadgwickFilter(_Filter):
    def __init__(self, *, beta: float = ..., zeta: float = ..., dt_max_s: float = ...,
                 earth: EarthFrame = ..., start: Literal["first_sample", "identity"] = ...) -> None: ...

class MadgwickFilterFixed(MadgwickFilter): ...

class RobustFilter(_Filter):
    # keywords: the fields of imuq_robust_config_f32_t (RobustFilter.default_config() lists
    # them; the one table in imuq/_imuq.c maps them), so this stub need not change with them
    def __init__(self, *, earth: EarthFrame = ..., **config: float) -> None: ...

class RobustFilterFixed(RobustFilter): ...
