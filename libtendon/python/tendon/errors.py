"""The one exception type of libtendon."""

from __future__ import annotations


class TendonError(ValueError):
    """Raised for every bad input or failed computation.

    ``code`` is the C API's status (a negative ``TENDON_E_*`` value, or 0 for
    problems caught in Python before the call), ``status`` its name, and the
    message names the offending quantity and value.
    """

    def __init__(self, message: str, code: int = 0, status: str = "invalid input") -> None:
        super().__init__(message)
        self.code = code
        self.status = status
