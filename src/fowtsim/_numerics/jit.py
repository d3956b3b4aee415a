"""The njit policy of fowtsim.

Every compiled kernel is cached on disk (``cache=True``) so that compilation is paid
once per machine, not once per process. ``NUMBA_DISABLE_JIT=1`` is honoured by numba
itself and turns every kernel back into plain Python, which is how the kernels are
debugged and how coverage sees them.
"""

from __future__ import annotations

from typing import Any, Callable

import numba


def njit(func: Callable | None = None, /, **kwargs: Any) -> Callable:
    """``numba.njit`` with fowtsim's defaults (``cache=True``, numpy error model, no fastmath).

    fastmath stays off on purpose: the BEMT kernel relies on IEEE semantics for
    signed zeros and for ``exp(-inf)`` in the loss factors.
    """
    kwargs.setdefault("cache", True)
    # numpy semantics for float division (inf/nan instead of ZeroDivisionError): the
    # kernels test for those cases themselves, and the checks cost time in hot loops.
    kwargs.setdefault("error_model", "numpy")
    if func is None:
        return numba.njit(**kwargs)
    return numba.njit(**kwargs)(func)
