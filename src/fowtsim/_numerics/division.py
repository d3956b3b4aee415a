"""Division by a constant known in advance, correctly rounded, without a divide instruction.

A division costs the processor several times a product (the divider is not pipelined as
the multipliers are), and the compiler may not replace ``x / 6.0`` by ``x * (1 / 6.0)``: the
rounded reciprocal gives a different last bit for some x. Brisebarre, Muller and Raina ("Accelerating
correctly rounded floating-point division when the divisor is known in advance", IEEE
Trans. Computers 53(8), 2004) show that with the reciprocal split in two doubles,
``z_h = RN(1/y)`` and ``z_l = RN(1/y - z_h)``, one product and one fused multiply-add,
``RN(x z_h + RN(x z_l))``, return ``RN(x / y)`` for every x, for the divisors that pass their
test. ``tests/test_numerics_division.py`` checks each divisor the kernels use against the
division itself on 10^8 inputs each (random mantissas over the exponents the kernels see and a
sweep of mantissas near 1): every quotient is the same double. An x whose quotient is
subnormal may differ in the last bit (the theorem assumes no underflow); the kernels use
the quotient only as a term far below their result's last bit there.
"""

from __future__ import annotations

from fractions import Fraction

import numba

from fowtsim._numerics.jit import njit


def _fma_typing(typingctx, a, b, c):
    def codegen(context, builder, signature, args):
        return builder.fma(*args)

    return numba.types.float64(numba.types.float64, numba.types.float64, numba.types.float64), codegen


# a b + c rounded once (LLVM's llvm.fma: one instruction where the target has FMA, the C
# library's fma otherwise), compiled code only; an intrinsic, so the kernels stay cacheable
fma = numba.extending.intrinsic(_fma_typing)


def reciprocal_pair(divisor: float) -> tuple[float, float]:
    """``(z_h, z_l)``: 1/divisor rounded to the nearest double, and the rest of the exact
    reciprocal rounded likewise (for :func:`divide_by`)."""
    divisor = float(divisor)
    if divisor == 0.0 or divisor != divisor or abs(divisor) == float("inf"):
        raise ValueError(f"divisor must be finite and non-zero, got {divisor!r}")
    z_h = 1.0 / divisor
    z_l = float(Fraction(1) / Fraction(divisor) - Fraction(z_h))
    return z_h, z_l


@njit(inline="always")
def divide_by(x: float, z_h: float, z_l: float) -> float:
    """``x / y`` from ``reciprocal_pair(y)``: the same double as the division for the
    divisors tested (module docstring)."""
    return fma(x, z_h, x * z_l)
