"""The one exception type of libtendon, and the C API's status codes."""

from __future__ import annotations

import enum


class Status(enum.IntEnum):
    """The C API's ``tendon_status`` values (stable, never renumbered):
    -1xx invalid input, -2xx numerical limits, -3xx optimiser, -9xx system.
    A test checks every member against the C library's own names."""

    OK = 0
    NULL_ARGUMENT = -101
    DIMENSION = -102
    NOT_FINITE = -103
    LIMITS = -104
    RANK_DEFICIENT = -105
    SINGULAR_SUBSET = -106
    INVALID_ARGUMENT = -107
    BUFFER_TOO_SMALL = -108
    NUMERICAL = -201
    TOO_LARGE = -202
    OPTIMIZER = -301
    OUT_OF_MEMORY = -901
    INTERNAL = -902


#: ``tendon_status_string`` of each status, so errors raised in Python carry
#: the same name as the C status they stand for.
STATUS_NAMES: dict[int, str] = {
    Status.OK: "ok", Status.NULL_ARGUMENT: "null argument", Status.DIMENSION: "dimension error",
    Status.NOT_FINITE: "non-finite input", Status.LIMITS: "invalid limits",
    Status.RANK_DEFICIENT: "rank-deficient structure matrix",
    Status.SINGULAR_SUBSET: "singular independent tendon set",
    Status.INVALID_ARGUMENT: "invalid argument", Status.BUFFER_TOO_SMALL: "buffer too small",
    Status.NUMERICAL: "numerical failure", Status.TOO_LARGE: "problem too large",
    Status.OPTIMIZER: "optimiser failure", Status.OUT_OF_MEMORY: "out of memory",
    Status.INTERNAL: "internal error",
}


class TendonError(ValueError):
    """Raised for every bad input or failed computation.

    ``code`` is the C API status the problem stands for (a negative
    ``TENDON_E_*`` value, :class:`Status`): the C call's own status, or for a
    problem caught in Python before the call the status the C API gives the
    same kind of problem (``Status.INVALID_ARGUMENT`` unless said otherwise).
    ``status`` is that status's name, and the message names the offending
    quantity, its value and what to do about it.
    """

    def __init__(self, message: str, code: int = Status.INVALID_ARGUMENT,
                 status: str | None = None) -> None:
        super().__init__(message)
        self.code = int(code)
        self.status = status if status is not None else STATUS_NAMES.get(self.code, "unknown status")


class TendonWarning(UserWarning):
    """Issued for input that is allowed but probably not what was meant:
    joint angles above 2*pi passed where radians are
    expected (degrees by mistake), a configuration outside the design's joint
    limits. Turn them into errors with ``warnings.simplefilter("error",
    tendon.TendonWarning)``."""


def warn(message: str) -> None:
    """Issue a TendonWarning attributed to the caller's own line: the first
    frame outside the tendon package, however deep inside it this is called."""
    import os
    import sys
    import warnings

    package = os.path.dirname(os.path.abspath(__file__))
    level, frame = 2, sys._getframe(1)
    while frame is not None and os.path.abspath(frame.f_code.co_filename).startswith(package):
        level, frame = level + 1, frame.f_back
    warnings.warn(message, TendonWarning, stacklevel=level)
