#!/usr/bin/env python3
"""Prints the octave polynomials of host/src/noise/flicker_band_structure.cpp: f(u) = u e^u E1(u) on
[a, 2a), a = 1, 2, 4, 8, 16, as power coefficients in s = 4 a / u - 3 (Chebyshev interpolation at 30
points, 40 digits, converted to the power form and trimmed where a coefficient falls below 5e-18).
Needs mpmath (Debian: apt-get install python3-mpmath; not a build or test dependency). Usage: python3 scripts/flicker_band_structure_coefficients.py"""
import mpmath as mp

mp.mp.dps = 40
POINTS = 30


def chebyshev(fun, n):
    xs = [mp.cos(mp.pi * (k + mp.mpf(1) / 2) / n) for k in range(n)]
    fs = [fun(x) for x in xs]
    c = [2 * mp.fsum(fs[k] * mp.cos(mp.pi * j * (k + mp.mpf(1) / 2) / n) for k in range(n)) / n
         for j in range(n)]
    c[0] /= 2
    return c


def power_form(c):
    t = [[mp.mpf(1)], [mp.mpf(0), mp.mpf(1)]]  # T_j's power coefficients
    for j in range(2, len(c)):
        up = [mp.mpf(0)] + [2 * x for x in t[j - 1]]
        t.append([x - y for x, y in zip(up, t[j - 2] + [mp.mpf(0)] * 2)])
    p = [mp.mpf(0)] * len(c)
    for j, cj in enumerate(c):
        for i, x in enumerate(t[j]):
            p[i] += cj * x
    return p


for a in (1, 2, 4, 8, 16):
    def f_of_s(s, a=a):
        u = 4 * a / (s + 3)
        return u * mp.exp(u) * mp.e1(u)
    c = chebyshev(f_of_s, POINTS)
    while abs(c[-1]) < 5e-18:
        c.pop()
    print('[%d, %d): %d' % (a, 2 * a, len(c)))
    print(', '.join('%.17g' % float(x) for x in power_form(c)))
