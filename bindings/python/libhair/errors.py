"""Exceptions: every libhair error code becomes one, carrying the library's message."""

from __future__ import annotations

from typing import Dict, Optional, Type

from . import _ffi


class HairError(Exception):
    """A libhair call failed.

    Attributes:
        code: the hair_result code (negative), e.g. -1 for HAIR_E_ARGUMENT.
        name: its C name, "HAIR_E_ARGUMENT".
        function: the C function that failed, when known ("hair_cluster_set_gc").
        message: the message, as the library worded it (hair_ctx_message) where
            the call leaves one, else worded by the bindings.
    """

    default_code = 0

    def __init__(self, message: str, code: Optional[int] = None, function: Optional[str] = None):
        super().__init__(message)
        self.code = self.default_code if code is None else code
        self.name = _ffi.RESULT_NAMES.get(self.code, "HAIR_E_UNKNOWN")
        self.function = function
        self.message = message

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.message!r}, code={self.code} {self.name})"


class ArgumentError(HairError, ValueError):
    """HAIR_E_ARGUMENT: a value out of range, not finite, or of the wrong shape."""

    default_code = _ffi.HAIR_E_ARGUMENT


class CapacityError(HairError):
    """HAIR_E_CAPACITY: the model's capacity (clusters, strands, ...) is exceeded."""

    default_code = _ffi.HAIR_E_CAPACITY


class StaleHandleError(HairError, LookupError):
    """HAIR_E_HANDLE: the cluster was deleted, belongs to another model, or its Model is gone."""

    default_code = _ffi.HAIR_E_HANDLE


class StateError(HairError, RuntimeError):
    """HAIR_E_STATE: the call is not allowed now (a cluster already subdivided, ...)."""

    default_code = _ffi.HAIR_E_STATE


class HairMemoryError(HairError, MemoryError):
    """HAIR_E_MEMORY: the memory block given to the context is too small."""

    default_code = _ffi.HAIR_E_MEMORY


class NotFoundError(HairError, LookupError):
    """HAIR_E_NOT_FOUND: nothing there (a bald scalp point has no owner)."""

    default_code = _ffi.HAIR_E_NOT_FOUND


_BY_CODE: Dict[int, Type[HairError]] = {
    cls.default_code: cls
    for cls in (ArgumentError, CapacityError, StaleHandleError, StateError, HairMemoryError, NotFoundError)
}


def error_for(code: int, message: str, function: Optional[str] = None) -> HairError:
    """The exception for a hair_result code: the subclass of HairError for that code."""
    return _BY_CODE.get(code, HairError)(message, code, function)
