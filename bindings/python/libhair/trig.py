"""libhair's tabulated trigonometry (paper §8): float32 in, float32 out, no libm.

The maximum absolute errors against double-precision libm are the
*_MAX_ERROR constants (sin/cos for |x| <= 2^24, acos over [-1, 1], atan2
over all finite inputs, exp(-x) for x >= 0).
"""

from __future__ import annotations

from ctypes import byref, c_float
from typing import Tuple

from ._ffi import TRIG_ACOS_MAX_ERROR, TRIG_ATAN2_MAX_ERROR, TRIG_EXP_MAX_ERROR, TRIG_SINCOS_MAX_ERROR, lib

__all__ = ["sin", "cos", "sincos", "acos", "atan2", "exp_neg", "SINCOS_MAX_ERROR", "ACOS_MAX_ERROR", "ATAN2_MAX_ERROR",
           "EXP_MAX_ERROR"]

SINCOS_MAX_ERROR = TRIG_SINCOS_MAX_ERROR
ACOS_MAX_ERROR = TRIG_ACOS_MAX_ERROR
ATAN2_MAX_ERROR = TRIG_ATAN2_MAX_ERROR
EXP_MAX_ERROR = TRIG_EXP_MAX_ERROR


def sin(x: float) -> float:
    """hair_sinf(x), x in radians."""
    return lib.hair_sinf(x)


def cos(x: float) -> float:
    """hair_cosf(x), x in radians."""
    return lib.hair_cosf(x)


def sincos(x: float) -> Tuple[float, float]:
    """(sin x, cos x) from one table lookup (hair_sincosf)."""
    s, c = c_float(), c_float()
    lib.hair_sincosf(x, byref(s), byref(c))
    return s.value, c.value


def acos(x: float) -> float:
    """hair_acosf(x): x clamped to [-1, 1], result in [0, pi]."""
    return lib.hair_acosf(x)


def atan2(y: float, x: float) -> float:
    """hair_atan2f(y, x), result in [-pi, pi]."""
    return lib.hair_atan2f(y, x)


def exp_neg(x: float) -> float:
    """hair_expf_neg(x): exp(-x) for x >= 0 from a table (0 beyond 32), 1 for x <= 0."""
    return lib.hair_expf_neg(x)
