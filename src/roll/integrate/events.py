"""The event machinery: the one place every stepper locates crossings.

Every switching surface of every model is linear in the native state inside a
mode, g = c0 x0 + c1 x1 + c2 (``g >= 0`` inside; :mod:`roll.models`).  Over a step
of length H a stepper knows g and its slope at both ends (the end slope is the
first RK stage of the next step, so it costs nothing).  Two tests find a crossing:

* a sign change, g(end) < 0: the crossing offset theta is the root of
  phi(theta) = g(RK substep of length theta), found by :func:`brent`;
* a grazing crossing, g(end) >= 0 but the cubic Hermite interpolant of g dips
  below zero (:func:`hermite_extremum`): the stepper evaluates phi at the
  interpolant's minimum and, if it is negative there, brackets the root with it.

:func:`brent` is R. P. Brent, *Algorithms for Minimization without Derivatives*
(Prentice-Hall 1973), ch. 4 (procedure ``zero``), stopped at
``|phi| <= LOCATE_FTOL`` (1e-13) or at the bracket width
4.4e-16 |b| + ``xtol``; the function to zero is a jitted function ``f(theta,
args)`` passed in with its argument tuple, so each stepper (the scalar and lane
kernels of :mod:`roll.integrate.kernel`, the chapter-5 kernel of
:mod:`roll.experiment.kernel`) brings its own phi and shares the iteration.
:func:`surface_coeffs` / :func:`surface_values` evaluate the model surfaces (and
capsize) at the step ends for the scalar and lane kernels.
"""
from __future__ import annotations

import math

from numba import njit

from roll import models as M
from roll.params import P_QCAP

LOCATE_FTOL = 1e-13  # |phi| at which a located crossing is accepted
MAX_BRENT_ITER = 100  # bound on the root finder's work per crossing
XTOL = 1e-16  # absolute part of Brent's bracket tolerance (scalar and lane kernels)


@njit(cache=True, inline="always")
def brent(f, args, a, fa, b, fb, xtol):
    """Root of ``f(theta, args)`` on the bracket [a, b] with fa * fb <= 0
    (fa = f(a), fb = f(b)), by Brent's method; see the module docstring.

    Inlined (``inline="always"``) on purpose: a jitted function passed as an
    argument across a real call is lowered as its Python object's address, a
    "dynamic global" that stops numba from caching the caller; inlined, the
    argument is only ever called, and no address is left in the machine code."""
    if fa == 0.0:
        return a
    if fb == 0.0:
        return b
    c, fc = a, fa
    d = b - a
    e = d
    for _ in range(MAX_BRENT_ITER):
        if (fb > 0.0) == (fc > 0.0):
            c, fc = a, fa
            d = b - a
            e = d
        if abs(fc) < abs(fb):
            a, b, c = b, c, b
            fa, fb, fc = fb, fc, fb
        tol = 4.4e-16 * abs(b) + xtol
        m = 0.5 * (c - b)
        if abs(m) <= tol or abs(fb) <= LOCATE_FTOL:
            return b
        if abs(e) >= tol and abs(fa) > abs(fb):
            s = fb / fa
            if a == c:
                pp = 2.0 * m * s
                qq = 1.0 - s
            else:
                qq = fa / fc
                r = fb / fc
                pp = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0))
                qq = (qq - 1.0) * (r - 1.0) * (s - 1.0)
            if pp > 0.0:
                qq = -qq
            else:
                pp = -pp
            if 2.0 * pp < min(3.0 * m * qq - abs(tol * qq), abs(e * qq)):
                e = d
                d = pp / qq
            else:
                d = m
                e = m
        else:
            d = m
            e = m
        a, fa = b, fb
        if abs(d) > tol:
            b += d
        else:
            b += tol if m > 0 else -tol
        fb = f(b, args)
    return b


@njit(cache=True)
def hermite_extremum(g0, g1, m0, m1, want_min):
    """Interior extremum of the cubic Hermite g(t), t in (0, 1), with values g0, g1
    and slopes m0, m1 (per unit t).  Returns (t, g(t)), or (-1, 0) if none."""
    A = 2.0 * g0 + m0 - 2.0 * g1 + m1
    B = -3.0 * g0 - 2.0 * m0 + 3.0 * g1 - m1
    C = m0
    best_t = -1.0
    best_g = 0.0
    # roots of 3A t^2 + 2B t + C
    qa = 3.0 * A
    qb = 2.0 * B
    if abs(qa) < 1e-300:
        cand0 = -C / qb if qb != 0.0 else -1.0
        cand1 = -1.0
    else:
        disc = qb * qb - 4.0 * qa * C
        if disc < 0.0:
            return -1.0, 0.0
        sq = math.sqrt(disc)
        qv = -0.5 * (qb + (sq if qb >= 0.0 else -sq))
        cand0 = qv / qa
        cand1 = C / qv if qv != 0.0 else -1.0
    for t in (cand0, cand1):
        if 0.0 < t < 1.0:
            g = ((A * t + B) * t + C) * t + g0
            if best_t < 0.0 or (want_min and g < best_g) or ((not want_min) and g > best_g):
                best_t = t
                best_g = g
    return best_t, best_g


@njit(cache=True, inline="always")
def grazing_bracket(f, args, g0, g1, d0, d1, H):
    """A grazing crossing inside a step of length H with g0 > 0, d0 < 0 < d1: if the
    cubic Hermite minimum of g is negative and ``f(theta, args)`` (the exact g after
    a substep theta) confirms it there, the bracket end (theta, f(theta)); else
    (-1, 0)."""
    tm, gm = hermite_extremum(g0, g1, d0, d1, True)
    if tm > 0.0 and gm < 0.0:
        gt = f(tm * H, args)
        if gt < 0.0:
            return tm * H, gt
    return -1.0, 0.0


@njit(cache=True, inline="always")
def point_inside(f, args, g0, g1, d0, d1, H):
    """On a surface just left (g0 <= 0, g1 < 0): a point where the step is back
    inside, at the cubic Hermite maximum of g confirmed by ``f(theta, args)``:
    (True, theta, f(theta)), or (False, 0, 0) (no crossing to locate)."""
    tm, gm = hermite_extremum(g0, g1, d0, d1, False)
    if tm > 0.0:
        gt = f(tm * H, args)
        if gt > 0.0:
            return True, tm * H, gt
    return False, 0.0, 0.0


@njit(cache=True)
def surface_coeffs(model, mode, k, ns, p):
    """(c0, c1, c2) of surface k of the model in ``mode``; k = ns is capsize,
    g = q_cap - q."""
    if k < ns:
        return M.surface(model, mode, k, p)
    a0, a1, a2 = M.q_coeffs(model, mode, p)
    return -a0, -a1, p[P_QCAP] - a2


@njit(cache=True, inline="always")
def surface_values(model, mode, k, ns, x0, x1, y0, y1, k0, k1, e0, e1, H, p):
    """Surface k over a step of length H from (x0, x1) with slope (k0, k1) to
    (y0, y1) with slope (e0, e1): its coefficients (c0, c1, c2), values g0, g1
    and scaled slopes d0, d1 at both ends (g = c0 x0 + c1 x1 + c2 > 0 inside).
    The one place these are evaluated: the scalar kernel and the lane kernel's
    screens must see the same numbers."""
    c0, c1, c2 = surface_coeffs(model, mode, k, ns, p)
    g0 = c0 * x0 + c1 * x1 + c2
    g1 = c0 * y0 + c1 * y1 + c2
    d0 = (c0 * k0 + c1 * k1) * H
    d1 = (c0 * e0 + c1 * e1) * H
    return c0, c1, c2, g0, g1, d0, d1
