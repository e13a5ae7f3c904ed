#!/usr/bin/python3
"""gen_minimax.py - minimax coefficients for the lvec math kernels.

Dev-time generator (not run by the build). Needs python3-mpmath:
    apt-get install -y --no-install-recommends python3-mpmath
    /usr/bin/python3 tools/gen_minimax.py > tools/minimax_coeffs.txt

Every kernel polynomial has the form
    f(r) ~ lead(r) + r^k * P(z),  z = r*r,  P of degree n in z,
and P is fitted by a weighted Remez exchange on z in [0, zmax] so that the
RELATIVE error of f is equi-oscillating (weight w(z) = r^k / f(r)):
    sin r  ~ r + r^3 P(z)           r in [0, pi/4]
    cos r  ~ 1 - z/2 + z^2 P(z)     r in [0, pi/4]
    atan t ~ t + t^3 P(z)           t in [0, tan(pi/8)]
    sin_h, cos_h: sin, cos on [0, 1.5708] (Kepler's half angle; cos_h for
    absolute error, weight z^2)
    asin x ~ x + x^3 P(z)           x in [0, 1/2]
The coefficients are then rounded to the target precision (binary32 or
binary64); the kernel tests measure the error of the rounded result.
"""
import struct
import sys

import mpmath as mp

mp.mp.dps = 60


def to_f32(x):
    return struct.unpack('f', struct.pack('f', float(x)))[0]


def hexs(v, prec):
    """C hex literal of a float value, trailing zero digits removed."""
    h = float(v).hex()
    mant, exp = h.split('p')
    if '.' in mant:
        mant = mant.rstrip('0').rstrip('.')
    return mant + 'p' + exp + ('f' if prec == 32 else '')


def series_or(fun, series, z):
    """fun(z) away from 0, its Taylor series near 0 (removable singularity)."""
    if z < mp.mpf('1e-12'):
        return series(z)
    return fun(z)


# g(z) = target for P, w(z) = weight (r^k / f(r)).
KERNELS = {
    'sin': dict(
        zmax=(mp.pi / 4) ** 2,
        g=lambda z: series_or(lambda u: (mp.sin(mp.sqrt(u)) - mp.sqrt(u)) / u ** mp.mpf(1.5),
                              lambda u: -mp.mpf(1) / 6 + u / 120 - u * u / 5040, z),
        w=lambda z: series_or(lambda u: u ** mp.mpf(1.5) / mp.sin(mp.sqrt(u)),
                              lambda u: u, z)),
    'cos': dict(
        zmax=(mp.pi / 4) ** 2,
        g=lambda z: series_or(lambda u: (mp.cos(mp.sqrt(u)) - 1 + u / 2) / (u * u),
                              lambda u: mp.mpf(1) / 24 - u / 720 + u * u / 40320, z),
        w=lambda z: z * z / mp.cos(mp.sqrt(z))),
    # Kepler's half angle x = E/2 in [0, pi/2], no reduction (fsw/lvec_kepler.c):
    # sin for relative error, cos for absolute error (it vanishes at pi/2)
    'sin_h': dict(
        zmax=mp.mpf('1.5708') ** 2,
        g=lambda z: series_or(lambda u: (mp.sin(mp.sqrt(u)) - mp.sqrt(u)) / u ** mp.mpf(1.5),
                              lambda u: -mp.mpf(1) / 6 + u / 120 - u * u / 5040, z),
        w=lambda z: series_or(lambda u: u ** mp.mpf(1.5) / mp.sin(mp.sqrt(u)),
                              lambda u: u, z)),
    'cos_h': dict(
        zmax=mp.mpf('1.5708') ** 2,
        g=lambda z: series_or(lambda u: (mp.cos(mp.sqrt(u)) - 1 + u / 2) / (u * u),
                              lambda u: mp.mpf(1) / 24 - u / 720 + u * u / 40320, z),
        w=lambda z: z * z),
    'atan': dict(
        zmax=mp.tan(mp.pi / 8) ** 2,
        g=lambda z: series_or(lambda u: (mp.atan(mp.sqrt(u)) - mp.sqrt(u)) / u ** mp.mpf(1.5),
                              lambda u: -mp.mpf(1) / 3 + u / 5 - u * u / 7, z),
        w=lambda z: series_or(lambda u: u ** mp.mpf(1.5) / mp.atan(mp.sqrt(u)),
                              lambda u: u, z)),
    'asin': dict(
        zmax=mp.mpf(1) / 4,
        g=lambda z: series_or(lambda u: (mp.asin(mp.sqrt(u)) - mp.sqrt(u)) / u ** mp.mpf(1.5),
                              lambda u: mp.mpf(1) / 6 + 3 * u / 40 + 15 * u * u / 336, z),
        w=lambda z: series_or(lambda u: u ** mp.mpf(1.5) / mp.asin(mp.sqrt(u)),
                              lambda u: u, z)),
}


def polyval(c, z):
    acc = mp.mpf(0)
    for cj in reversed(c):
        acc = acc * z + cj
    return acc


def remez(g, w, a, b, n, iters=30):
    """Weighted minimax: min over P (deg n) of max |w (P - g)| on [a, b]."""
    m = n + 2
    ref = [(a + b) / 2 - (b - a) / 2 * mp.cos(mp.pi * i / (m - 1)) for i in range(m)]
    grid = [(a + b) / 2 - (b - a) / 2 * mp.cos(mp.pi * i / 3000) for i in range(3001)]
    gg = [g(x) for x in grid]
    ww = [w(x) for x in grid]
    c = None
    E = mp.mpf(0)
    for _ in range(iters):
        A = mp.matrix(m, m)
        rhs = mp.matrix(m, 1)
        for i, x in enumerate(ref):
            for j in range(n + 1):
                A[i, j] = x ** j
            A[i, n + 1] = (-1) ** i / w(x)
            rhs[i] = g(x)
        sol = mp.lu_solve(A, rhs)
        c = [sol[j] for j in range(n + 1)]
        E = sol[n + 1]
        err = [ww[i] * (polyval(c, grid[i]) - gg[i]) for i in range(len(grid))]
        # one extremum per run of constant sign
        ext = []
        start = 0
        for i in range(1, len(grid) + 1):
            if i == len(grid) or mp.sign(err[i]) != mp.sign(err[start]):
                k = max(range(start, i), key=lambda q: abs(err[q]))
                ext.append(k)
                start = i
        while len(ext) > m:
            if abs(err[ext[0]]) < abs(err[ext[-1]]):
                ext.pop(0)
            else:
                ext.pop()
        if len(ext) < m:
            break
        ref = [grid[k] for k in ext]
        emax = max(abs(err[k]) for k in ext)
        emin = min(abs(err[k]) for k in ext)
        if emax - emin < emax * mp.mpf('1e-4'):
            break
    emax = max(abs(ww[i] * (polyval(c, grid[i]) - gg[i])) for i in range(len(grid)))
    return c, emax


def main():
    # (kernel, precision, degree of P); degrees chosen from the table printed below
    plan = [('sin', 32, 2), ('cos', 32, 2), ('atan', 32, 4), ('asin', 32, 4),
            ('sin', 64, 5), ('cos', 64, 5), ('atan', 64, 10), ('asin', 64, 12),
            ('sin_h', 32, 3), ('cos_h', 32, 3), ('sin_h', 64, 7), ('cos_h', 64, 7)]
    out = sys.stdout
    out.write('# generated by tools/gen_minimax.py (mpmath %s); do not edit\n' % mp.__version__)
    out.write('# Relative error of the unrounded minimax fit, per degree n of P:\n')
    for name in ('sin', 'cos', 'atan', 'asin', 'sin_h', 'cos_h'):
        k = KERNELS[name]
        for n in range(1, 14):
            _, e = remez(k['g'], k['w'], k['zmax'] * mp.mpf('1e-6'), k['zmax'], n)
            out.write('#   %-4s n=%2d  rel err %.3e (2^%.1f)\n'
                      % (name, n, float(e), float(mp.log(e, 2))))
            if e < mp.mpf(2) ** -60:
                break
    for name, prec, n in plan:
        k = KERNELS[name]
        c, e = remez(k['g'], k['w'], k['zmax'] * mp.mpf('1e-6'), k['zmax'], n)
        out.write('\n%s binary%d: P degree %d, fit rel err %.3e (2^%.1f)\n'
                  % (name, prec, n, float(e), float(mp.log(e, 2))))
        for j, cj in enumerate(c):
            if prec == 32:
                v = to_f32(cj)
                out.write('  c%d = %s  /* %.9e */\n' % (j, hexs(v, 32), v))
            else:
                v = float(cj)
                out.write('  c%d = %s  /* %.17e */\n' % (j, hexs(v, 64), v))



def split(value, bits):
    """Cody-Waite split: parts with the given significant bits (last: full)."""
    parts = []
    rest = value
    for b in bits:
        e = mp.floor(mp.log(abs(rest), 2))
        q = mp.mpf(2) ** (e - b + 1)
        p = mp.nint(rest / q) * q
        parts.append(p)
        rest = rest - p
    return parts, rest


def splits():
    out = sys.stdout
    out.write('\n# Split constants (each part exact in the target precision):\n')
    plan = [('pi/2', mp.pi / 2, 32, [11, 11, 24]), ('pi/2', mp.pi / 2, 64, [33, 20, 53]),
            ('2pi', 2 * mp.pi, 32, [13, 24]), ('2pi', 2 * mp.pi, 64, [35, 53]),
            ('pi', mp.pi, 32, [24, 24]), ('pi', mp.pi, 64, [53, 53]),
            ('pi/2', mp.pi / 2, 32, [24, 24]), ('pi/2', mp.pi / 2, 64, [53, 53]),
            ('pi/4', mp.pi / 4, 32, [24, 24]), ('pi/4', mp.pi / 4, 64, [53, 53]),
            ('2/pi', 2 / mp.pi, 32, [24]), ('2/pi', 2 / mp.pi, 64, [53]),
            ('1/(2pi)', 1 / (2 * mp.pi), 32, [24]), ('1/(2pi)', 1 / (2 * mp.pi), 64, [53]),
            ('tan(pi/8)', mp.tan(mp.pi / 8), 32, [24]), ('tan(pi/8)', mp.tan(mp.pi / 8), 64, [53])]
    for name, v, prec, bits in plan:
        parts, rest = split(v, bits)
        out.write('%s binary%d, bits %s, tail %.3e:\n' % (name, prec, bits, float(rest)))
        for p in parts:
            if prec == 32:
                f = to_f32(p)
                assert mp.mpf(f) == p
                out.write('  %s  /* %.9e */\n' % (hexs(f, 32), f))
            else:
                f = float(p)
                assert mp.mpf(f) == p
                out.write('  %s  /* %.17e */\n' % (hexs(f, 64), f))


if __name__ == '__main__':
    main()
    splits()
