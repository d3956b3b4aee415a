"""Naming the compiled kernels for Linux ``perf``.

numba's machine code lives in anonymous memory, so ``perf report`` shows its samples as bare
addresses. :func:`write_perf_map` writes the map file ``perf`` reads for such code
(``/tmp/perf-<pid>.map``: start, size and name of each function), so that the report names
every kernel (docs/developer.md, "Profiling the compiled kernels"). Kernels loaded from
numba's on-disk cache carry no symbol table: profile with an empty ``$FOWTSIM_CACHE_DIR`` so
that they compile in the process.
"""

from __future__ import annotations

import gc
import os
import weakref
from pathlib import Path

from numba.core.dispatcher import Dispatcher


_PROXIES = (weakref.ProxyType, weakref.CallableProxyType)


def _library_functions(library, seen: set, found: dict) -> None:
    if id(library) in seen:
        return
    seen.add(id(library))
    module = getattr(library, "_final_module", None)
    if module is not None:
        for function in module.functions:
            if function.is_declaration:
                continue
            address = library.get_pointer_to_function(function.name)
            if address:
                found[address] = function.name
    for linked in getattr(library, "_linking_libraries", ()):
        _library_functions(linked, seen, found)


def write_perf_map(path: str | Path | None = None) -> Path:
    """Write the ``perf`` map of every function numba compiled in this process (default
    ``/tmp/perf-<pid>.map``) and return its path. A function's size is the distance to the
    next one found (their code is laid out in address order within a library)."""
    found: dict[int, str] = {}
    seen: set = set()
    for obj in gc.get_objects():
        if type(obj) in _PROXIES:
            continue  # numba keeps proxies to its dispatchers; one whose dispatcher is gone raises on any use
        if isinstance(obj, Dispatcher):
            for compiled in obj.overloads.values():
                _library_functions(compiled.library, seen, found)
    target = Path(path) if path is not None else Path(f"/tmp/perf-{os.getpid()}.map")
    addresses = sorted(found)
    with open(target, "w") as fh:
        for k, address in enumerate(addresses):
            size = addresses[k + 1] - address if k + 1 < len(addresses) else 0x10000
            fh.write(f"{address:x} {min(size, 0x100000):x} {found[address]}\n")
    return target
