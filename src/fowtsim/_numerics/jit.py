"""The njit policy of fowtsim.

Every compiled kernel is cached on disk (``cache=True``) so that compilation is paid
once per machine, not once per process. ``NUMBA_DISABLE_JIT=1`` is honoured by numba
itself and turns every kernel back into plain Python, which is how the kernels are
debugged and how coverage sees them.

numba checks a cached kernel against its own source file only, not against the kernels it
calls from other modules: after an edit of, say, the controller step, the floating-turbine
loop that calls it would load its stale machine code and give the old results without a
word. So the cache lives in a folder keyed by a hash of every source file of fowtsim and
the numba version (``$FOWTSIM_CACHE_DIR/numba/<hash>``, or ``~/.cache/fowtsim/numba/<hash>``):
any change of the package compiles afresh. A ``NUMBA_CACHE_DIR`` the user sets is used as
it is.

Python's cyclic garbage collector is paused while numba compiles (module end): a
compilation makes many objects, the collector's full passes walk the whole heap each time
it has grown by a quarter, and in a compiling process those passes took 15-17 % of the
time. ``FOWTSIM_PAUSE_GC_WHILE_COMPILING=off`` leaves the collector running.
"""

from __future__ import annotations

import functools
import gc
import hashlib
import os
from pathlib import Path
from typing import Any, Callable

import numba
import numba.core.event
import numba.extending


def cache_root() -> Path:
    """``$FOWTSIM_CACHE_DIR``, else ``fowtsim`` in the XDG cache folder (``~/.cache``)."""
    if os.environ.get("FOWTSIM_CACHE_DIR"):
        return Path(os.environ["FOWTSIM_CACHE_DIR"])
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "fowtsim"


def cache_enabled(variable: str) -> bool:
    """Whether the disk cache switched by the environment variable ``variable`` is on (it
    is unless set to off, 0, false or no)."""
    return os.environ.get(variable, "on").strip().lower() not in ("off", "0", "false", "no")


def source_hash(package: Path | None = None) -> str:
    """A hash of the Python sources under ``package`` (default: fowtsim's own) and the
    numba version (16 hex digits)."""
    package = package or Path(__file__).resolve().parents[1]
    digest = hashlib.sha256(numba.__version__.encode())
    for path in sorted(package.rglob("*.py")):
        digest.update(path.relative_to(package).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


@functools.lru_cache(maxsize=1)
def fowtsim_source_hash() -> str:
    """:func:`source_hash` of fowtsim itself, made once per process: what results cached on
    disk that depend on fowtsim's code (the kernels, the steady schedules) are keyed by."""
    return source_hash()


if not os.environ.get("NUMBA_CACHE_DIR"):
    # must be set before the first kernel is decorated: numba's cache locator reads it then
    numba.config.CACHE_DIR = str(cache_root() / "numba" / fowtsim_source_hash())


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


prange = numba.prange


def set_threads(n: int) -> None:
    """Run this process's parallel kernels on ``n`` threads of numba's pool (the rotor's
    sector solves with ``threads > 1``); the pool's size is fixed when numba starts
    (``NUMBA_NUM_THREADS``, by default the number of cores)."""
    limit = int(numba.config.NUMBA_NUM_THREADS)
    if not 1 <= n <= limit:
        raise ValueError(f"threads must be 1..{limit} (numba's pool, NUMBA_NUM_THREADS={limit}), got {n}")
    numba.set_num_threads(n)


def _cycle_counter_typing(typingctx):
    from llvmlite import ir
    from numba.core import cgutils

    def codegen(context, builder, signature, args):
        fn = cgutils.get_or_insert_function(builder.module, ir.FunctionType(ir.IntType(64), []),
                                            "llvm.readcyclecounter")
        return builder.call(fn, [])

    return numba.types.int64(), codegen


# the processor's cycle counter (x86: rdtsc; 0 where the target has none), compiled code
# only; an LLVM intrinsic, not a ctypes call, so the kernels that read it stay cacheable
cycle_counter = numba.extending.intrinsic(_cycle_counter_typing)


def _unliteral_typing(typingctx, value):
    general = numba.types.unliteral(value)

    def codegen(context, builder, signature, args):
        return context.cast(builder, args[0], signature.args[0], signature.return_type)

    return general(value), codegen


# ``value`` typed as a variable of its type, not as a compile-time constant: numba compiles a
# kernel called with a constant (``True``, ``0``) for that constant (2026-12-25: the BEMT's
# station solve four times over, once each for warm ``True``, ``False``, any bool and a
# prange's unsigned index); a call with ``unliteral(True)`` takes the one general version
unliteral = numba.extending.intrinsic(_unliteral_typing)


def _fetch_add_typing(typingctx, counters, index, value):
    from numba.core import cgutils

    if not (isinstance(counters, numba.types.Array) and counters.dtype == numba.types.int64
            and isinstance(index, numba.types.Integer) and isinstance(value, numba.types.Integer)):
        return None

    def codegen(context, builder, signature, args):
        array_type, index_type, value_type = signature.args
        array = context.make_array(array_type)(context, builder, args[0])
        at = context.cast(builder, args[1], index_type, numba.types.intp)
        ptr = cgutils.get_item_pointer(context, builder, array_type, array, [at], wraparound=False)
        add = context.cast(builder, args[2], value_type, numba.types.int64)
        return builder.atomic_rmw("add", ptr, add, "seq_cst")

    return numba.types.int64(counters, index, value), codegen


# counters[index] += value as one indivisible step, returning the value before it: the
# threads of a parallel region claim work from a shared counter with it (compiled code
# only; an LLVM atomicrmw, no bounds check: index must lie in counters)
fetch_add = numba.extending.intrinsic(_fetch_add_typing)


def _slot_pointer(context, builder, array_type, array_value, index_type, index_value):
    from numba.core import cgutils

    array = context.make_array(array_type)(context, builder, array_value)
    at = context.cast(builder, index_value, index_type, numba.types.intp)
    return cgutils.get_item_pointer(context, builder, array_type, array, [at], wraparound=False)


def _int64_slots(counters, index) -> bool:
    return (isinstance(counters, numba.types.Array) and counters.dtype == numba.types.int64
            and isinstance(index, numba.types.Integer))


def _atomic_load_typing(typingctx, counters, index):
    if not _int64_slots(counters, index):
        return None

    def codegen(context, builder, signature, args):
        ptr = _slot_pointer(context, builder, signature.args[0], args[0], signature.args[1], args[1])
        return builder.load_atomic(ptr, "seq_cst", 8)

    return numba.types.int64(counters, index), codegen


# counters[index] read as one indivisible step, ordered after every earlier atomic of
# this thread and seeing the newest value of it (a plain read may be hoisted out of a spin
# loop); unlike fetch_add(counters, index, 0) it leaves the cache line shared, so a thread
# that waits on a slot does not take the line from the thread that will write it
atomic_load = numba.extending.intrinsic(_atomic_load_typing)


def _atomic_store_typing(typingctx, counters, index, value):
    if not (_int64_slots(counters, index) and isinstance(value, numba.types.Integer)):
        return None

    def codegen(context, builder, signature, args):
        ptr = _slot_pointer(context, builder, signature.args[0], args[0], signature.args[1], args[1])
        builder.store_atomic(context.cast(builder, args[2], signature.args[2], numba.types.int64), ptr, "seq_cst", 8)
        return context.get_dummy_value()

    return numba.types.none(counters, index, value), codegen


# counters[index] = value as one indivisible step, after every earlier write of this
# thread: a thread that then reads the value (atomic_load) sees those writes too
atomic_store = numba.extending.intrinsic(_atomic_store_typing)


def _compare_exchange_typing(typingctx, counters, index, expected, value):
    if not (_int64_slots(counters, index) and isinstance(expected, numba.types.Integer)
            and isinstance(value, numba.types.Integer)):
        return None

    def codegen(context, builder, signature, args):
        ptr = _slot_pointer(context, builder, signature.args[0], args[0], signature.args[1], args[1])
        old = context.cast(builder, args[2], signature.args[2], numba.types.int64)
        new = context.cast(builder, args[3], signature.args[3], numba.types.int64)
        pair = builder.cmpxchg(ptr, old, new, "seq_cst", "seq_cst")
        return builder.extract_value(pair, 0)

    return numba.types.int64(counters, index, expected, value), codegen


# if counters[index] == expected, counters[index] = value, as one indivisible step;
# returns the value found (== expected: the exchange was made). Two threads that race to
# move a slot out of one state: exactly one of them does
compare_exchange = numba.extending.intrinsic(_compare_exchange_typing)


def _spin_pause_typing(typingctx):
    import platform

    from llvmlite import ir
    from numba.core import cgutils

    x86 = platform.machine().lower() in ("x86_64", "amd64", "i386", "i686")

    def codegen(context, builder, signature, args):
        if x86:
            fn = cgutils.get_or_insert_function(builder.module, ir.FunctionType(ir.VoidType(), []),
                                                "llvm.x86.sse2.pause")
            builder.call(fn, [])
        return context.get_dummy_value()

    return numba.types.none(), codegen


# one pass of a wait loop: x86's `pause` (the core neither floods its pipeline with
# speculative reads of the slot nor starves a sibling hardware thread); nothing elsewhere
spin_pause = numba.extending.intrinsic(_spin_pause_typing)


def _thread_yield_typing(typingctx):
    import sys

    from llvmlite import ir
    from numba.core import cgutils

    posix = sys.platform != "win32"

    def codegen(context, builder, signature, args):
        if posix:  # a symbol of the C library, resolved when the kernel is loaded: cacheable
            fn = cgutils.get_or_insert_function(builder.module, ir.FunctionType(ir.IntType(32), []), "sched_yield")
            builder.call(fn, [])
        return context.get_dummy_value()

    return numba.types.none(), codegen


# give this thread's processor to another runnable thread, if there is one (POSIX
# sched_yield; 4-5 us a call on this project's VM; nothing on Windows)
thread_yield = numba.extending.intrinsic(_thread_yield_typing)

YIELD_AFTER_CYCLES = 1 << 17  # about 50 us at 2.6 GHz
YIELD_AFTER_PASSES = 1 << 12  # where there is no cycle counter: about 120 us of x86 pauses


@njit(inline="always")
def wait_pass(passes: int, since: int) -> int:
    """One pass of a loop that waits for another thread: a pause, and once the wait has
    lasted ``YIELD_AFTER_CYCLES`` a yield of the processor each pass, so that a thread
    waiting for one that shares its processor (more threads than cores) does not hold it
    for its whole time slice. ``passes``: the passes of this wait before this one;
    ``since``: what the last pass returned (0 at the first). Returns the new ``since``."""
    spin_pause()
    if passes % 256 != 255:
        return since  # the clock read now and then: a wait of a few us stays a pause loop
    now = cycle_counter()
    if now == 0:
        if passes >= YIELD_AFTER_PASSES:
            thread_yield()
        return since
    if since == 0:
        return now
    if now - since > YIELD_AFTER_CYCLES:
        thread_yield()
    return since


def _holds_array(ty) -> bool:
    if isinstance(ty, numba.types.Array):
        return True
    return isinstance(ty, numba.types.BaseTuple) and any(_holds_array(t) for t in ty.types)


def _without_owner(context, builder, ty, value):
    """``value`` with the owner (numba's meminfo, and the Python parent) of every array in
    it, nested tuples included, set to null; data, shape and strides unchanged."""
    from numba.core import cgutils

    if not _holds_array(ty):
        return value
    if isinstance(ty, numba.types.Array):
        array = context.make_array(ty)(context, builder, value)
        array.meminfo = cgutils.get_null_value(array.meminfo.type)
        array.parent = cgutils.get_null_value(array.parent.type)
        return array._getvalue()
    for i, member in enumerate(ty.types):
        if _holds_array(member):
            item = _without_owner(context, builder, member, builder.extract_value(value, i))
            value = builder.insert_value(value, item, i)
    return value


def _borrowed_typing(typingctx, value):
    def codegen(context, builder, signature, args):
        out = _without_owner(context, builder, signature.args[0], args[0])
        # a call's result is a new reference: members that keep an owner (none of the
        # arrays) are counted once more, as the caller will count them down
        context.nrt.incref(builder, signature.return_type, out)
        return out

    return value(value), codegen


# An array, or a (named) tuple of arrays and other members, whose arrays no longer own
# their memory: the same data, shape and strides with a null meminfo (any other value comes
# back as it is). numba counts an array's owner up and down (an atomic add, `lock xadd` on
# x86, through a call) wherever a value holding it is bound, a struct of arrays member by
# member: some 3600 times a step of the coupled loop. For a null owner a count is a test
# and a return. Only for compiled code that runs while the original is alive (a time
# loop's arguments, held by its Python caller for the call); a borrowed array must not be
# returned, kept beyond the call or boxed.
borrowed = numba.extending.intrinsic(_borrowed_typing)


def dispatch_on_first(stub: Callable, implementations: dict[type, Callable], inline: str = "never") -> Callable:
    """Make ``stub`` callable from compiled code, with the implementation chosen when the
    caller is compiled by the NamedTuple class of its first argument (a model choice made
    before the kernel is compiled, not a mode flag inside it). Each implementation is a
    plain Python function with ``stub``'s parameters; numba compiles it in place
    (``inline="always"``: into the caller, for implementations that take many arrays)."""
    from numba.extending import overload

    @functools.wraps(stub)  # numba reads the typing function's signature: the stub's
    def select(*args):
        return implementations.get(getattr(args[0], "instance_class", None))

    overload(stub, inline=inline)(select)
    return stub


class _CyclicGCPausedWhileCompiling(numba.core.event.Listener):
    """Python's cyclic collector off for the outermost numba compilation (the kernels it
    calls compile inside it), back on after it, also when it raises.

    A compilation builds the IR, types and LLVM modules of a kernel: many objects, some in
    reference cycles, most freed once it ends. With the collector on, the heap's growth
    during compilation (numba's types, the overloads, the linked libraries, all long-lived)
    keeps triggering full passes over everything alive. Measured 2026-12-25 (AMD EPYC Zen 5,
    2 vCPUs) with ``gc.callbacks``: ``tests/sim/test_floating.py`` with an empty kernel cache
    spent 18.7-19.6 s of its 113-115 s in 52 full passes (5 passes, 0.53 s, in 90 s when
    paused); a first ``fowtsim run`` of the DLC
    1.6 hour 16.4 s of 113 s in 50. The cycles made during a compilation wait for the first
    collection after it; numba compiles under its global lock, so the depth is one thread's.
    """

    def __init__(self) -> None:
        self.depth = 0
        self.resume = False

    def on_start(self, event) -> None:
        if self.depth == 0:
            self.resume = gc.isenabled()
            gc.disable()
        self.depth += 1

    def on_end(self, event) -> None:
        self.depth -= 1
        if self.depth == 0 and self.resume:
            gc.enable()


if cache_enabled("FOWTSIM_PAUSE_GC_WHILE_COMPILING"):
    numba.core.event.register("numba:compile", _CyclicGCPausedWhileCompiling())
