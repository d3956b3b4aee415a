"""Sine and cosine of many angles at once, in a form the compiler vectorises.

``math.sin`` and ``math.cos`` call the C library once per angle (a call, and branches on the
argument's size inside it), so a loop over a thousand wave components cannot use the
processor's vector units. :func:`sincos` computes them in straight-line arithmetic, inlined
into such a loop:
the argument reduced by pi/2 in three parts (Cody and Waite: the first two products exact
for |x| below about 2^20 pi/2, the remainder then good to about 1e-21 rad, far beyond the
~1e4 rad an hour of waves reaches; tested to 8e5), then fdlibm's minimax
polynomials of the reduced angle (Sun Microsystems' __kernel_sin and __kernel_cos, the
compensated form of the cosine), and the quadrant chosen by selects, not branches. The
result is within about one unit in the last place of the correctly rounded value (the C
library's is within one half), so it may differ from ``math.sin`` in the last bit.
"""

from __future__ import annotations

from fowtsim._numerics.jit import njit

_TWO_OVER_PI = 6.36619772367581382433e-01
_ROUND = 6755399441055744.0        # 1.5 * 2**52: x + _ROUND - _ROUND rounds x to an integer
_PIO2_1 = 1.57079632673412561417e+00   # first 33 bits of pi/2
_PIO2_2 = 6.07710050630396597660e-11   # next 33 bits
_PIO2_3 = 2.02226624879595063154e-21   # pi/2 - _PIO2_1 - _PIO2_2
_S1, _S2, _S3 = -1.66666666666666324348e-01, 8.33333333332248946124e-03, -1.98412698298579493134e-04
_S4, _S5, _S6 = 2.75573137070700676789e-06, -2.50507602534068634195e-08, 1.58969099521155010221e-10
_C1, _C2, _C3 = 4.16666666666666019037e-02, -1.38888888888741095749e-03, 2.48015872894767294178e-05
_C4, _C5, _C6 = -2.75573143513906633035e-07, 2.08757232129817482790e-09, -1.13596475577881948265e-11


@njit(inline="always")
def sincos(x: float) -> tuple[float, float]:
    """(sin x, cos x) for |x| up to about 8e5 rad (see the module docstring)."""
    fn = (x * _TWO_OVER_PI + _ROUND) - _ROUND
    r = ((x - fn * _PIO2_1) - fn * _PIO2_2) - fn * _PIO2_3   # x - fn pi/2, |r| <= pi/4
    z = r * r
    sin_r = r + z * r * (_S1 + z * (_S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))))
    hz = 0.5 * z
    w = 1.0 - hz
    cos_r = w + (((1.0 - w) - hz) + z * z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * _C6))))))
    q = int(fn) & 3
    s = cos_r if q & 1 else sin_r
    c = sin_r if q & 1 else cos_r
    s = -s if q & 2 else s
    c = -c if (q + 1) & 2 else c
    return s, c
