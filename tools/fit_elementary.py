#!/usr/bin/env python3
"""The minimax coefficients of att__atan2, att__sin, att__cos (_f64/_f32) (templates/c/elementary.c.j2).

Model:  atan(u) ~= u + u*z*P(z),  z = u*u,  |u| <= UMAX (slightly > tan(pi/8)).

P is fitted by a weighted Remez exchange (mpmath, 60 digits) minimising the
*relative* error of atan:  w(z) * (P(z) - f(z)),  f(z) = (atan(s)-s)/(s*z),
w(z) = s*z/atan(s),  s = sqrt(z).

Coefficients are then rounded greedily to the target format (binary64 or
binary32): round c0, re-run Remez on the remaining coefficients with c0 fixed,
round c1, ... so later coefficients absorb the rounding of earlier ones.
The script prints the C literals and the max relative error of the rounded
polynomial (evaluated exactly in mpmath, i.e. approximation error only);
tests/test_elementary.py checks that the emitted C holds exactly these.

Usage: python tools/fit_atan2.py            (about 8 s)
"""
import struct
import mpmath as mp

from collections import namedtuple

mp.mp.dps = 60
Model = namedtuple("Model", "f w zmax")   # fit P(z) to f(z) on (0, zmax], minimising max |w (P - f)|


def _atan():
    umax = mp.mpf('0.41422')              # tan(pi/8) = 0.41421356..., small margin
    return Model(lambda z: (mp.atan(mp.sqrt(z)) - mp.sqrt(z)) / (mp.sqrt(z) * z),
                 lambda z: mp.sqrt(z) * z / mp.atan(mp.sqrt(z)), umax * umax)


def _sin():
    """sin(s) = s + s^3 P(z), z = s^2, |s| <= pi/4 (+ margin), relative error."""
    smax = mp.pi / 4 * mp.mpf('1.0001')
    return Model(lambda z: (mp.sin(mp.sqrt(z)) - mp.sqrt(z)) / (mp.sqrt(z) * z),
                 lambda z: mp.sqrt(z) * z / mp.sin(mp.sqrt(z)), smax * smax)


def _cos():
    """cos(s) = 1 - z/2 + z^2 P(z), relative error."""
    smax = mp.pi / 4 * mp.mpf('1.0001')
    return Model(lambda z: (mp.cos(mp.sqrt(z)) - 1 + z / 2) / (z * z),
                 lambda z: z * z / mp.cos(mp.sqrt(z)), smax * smax)


def rnd(c, fmt):
    if fmt == 'd':
        return mp.mpf(float(c))
    return mp.mpf(struct.unpack('f', struct.pack('f', float(c)))[0])


def remez(model, nfree, fixed, grid, iters=30):
    """fixed: list of already-fixed low coefficients (c0..c_{k-1}).
    Fit c_k..c_{k+nfree-1} of P(z)=sum c_j z^j minimising max |w*(P-f)|."""
    f, w, ZMAX = model
    k = len(fixed)

    def g(z):  # what the free part must approximate
        return f(z) - sum(c * z**j for j, c in enumerate(fixed))
    n = nfree + 1  # reference points
    # initial reference: Chebyshev points on (0, ZMAX]
    ref = [ZMAX * (1 - mp.cos(mp.pi * (i + 1) / (n + 0.5))) / 2 for i in range(n)]
    ref = [min(max(r, ZMAX * mp.mpf('1e-6')), ZMAX) for r in ref]
    ref[-1] = ZMAX
    gvals = {z: g(z) for z in grid}
    wvals = {z: w(z) for z in grid}
    coef = None
    for it in range(iters):
        A = mp.matrix(n, n)
        b = mp.matrix(n, 1)
        for i, z in enumerate(ref):
            for j in range(nfree):
                A[i, j] = z ** (k + j)
            A[i, nfree] = (-1) ** i / w(z)
            b[i] = g(z)
        sol = mp.lu_solve(A, b)
        coef = [sol[j] for j in range(nfree)]
        E = sol[nfree]
        err = [wvals[z] * (sum(c * z ** (k + j) for j, c in enumerate(coef)) - gvals[z]) for z in grid]
        # new reference: one extremum per sign-alternating run
        runs = []
        cur = [0]
        for i in range(1, len(grid)):
            if mp.sign(err[i]) == mp.sign(err[cur[0]]) or err[i] == 0:
                cur.append(i)
            else:
                runs.append(cur); cur = [i]
        runs.append(cur)
        ext = [max(r, key=lambda i: abs(err[i])) for r in runs]
        while len(ext) > n:   # drop the smallest at an end
            if abs(err[ext[0]]) < abs(err[ext[-1]]):
                ext.pop(0)
            else:
                ext.pop()
        if len(ext) < n:
            break
        newref = [grid[i] for i in ext]
        emax = max(abs(e) for e in err)
        if abs(emax - abs(E)) / emax < mp.mpf('1e-8'):
            ref = newref
            break
        ref = newref
    return coef


def fit(model, deg, fmt, ngrid=1500):
    f, w, ZMAX = model
    # grid dense near both ends
    grid = [ZMAX * (1 - mp.cos(mp.pi * i / (ngrid - 1))) / 2 for i in range(1, ngrid)]
    fixed = []
    for i in range(deg + 1):
        coef = remez(model, deg + 1 - i, fixed, grid)
        fixed.append(rnd(coef[0], fmt))
    # final error of the rounded polynomial (exact evaluation)
    fine = [ZMAX * (1 - mp.cos(mp.pi * i / 4000)) / 2 for i in range(1, 4001)]
    emax = max(abs(w(z) * (sum(c * z**j for j, c in enumerate(fixed)) - f(z))) for z in fine)
    return fixed, emax


def c_hex(x, fmt):
    """C99 hexadecimal literal of a binary64 / binary32 value (f32: 6 hex digits, F suffix)."""
    text = float(x).hex()
    if fmt == 'f':
        mant, exp = text.split('p')
        text = mant.rstrip('0').rstrip('.') + 'p' + exp + 'f'
    return text


def _round_bits(v, bits):
    """v rounded to `bits` significant bits."""
    e = int(mp.floor(mp.log(abs(v), 2))) - bits + 1
    return mp.nint(v / mp.mpf(2) ** e) * mp.mpf(2) ** e


def constants():
    """name -> (C literal, note) of every constant of the atan2 kernels."""
    out = {}
    for fn, model, degs in (('', _atan(), (10, 4)), ('S', _sin(), (5, 2)), ('K', _cos(), (5, 2))):
        for P, fmt, deg in (('64', 'd', degs[0]), ('32', 'f', degs[1])):
            coef, err = fit(model, deg, fmt)
            for j, c in enumerate(coef):
                out[f'{fn}C{j}_{P}'] = (c_hex(c, fmt), f'max rel. approx error 2^{float(mp.log(err, 2)):.2f}')
    pio4 = mp.pi / 4
    hi = mp.floor(mp.mpf(float(pio4)) * 2**49) / 2**49      # 49 significant bits: k*hi exact, k <= 4
    out['PIO4_HI_64'], out['PIO4_LO_64'] = (c_hex(hi, 'd'), ''), (c_hex(pio4 - hi, 'd'), '')
    hf = mp.floor(pio4 * 2**20) / 2**20                       # 21 significant bits
    out['PIO4_HI_32'], out['PIO4_LO_32'] = (c_hex(hf, 'f'), ''), (c_hex(rnd(pio4 - hf, 'f'), 'f'), '')
    for P, fmt, bits, mant in (('64', 'd', 28, 53), ('32', 'f', 12, 24)):   # Cody-Waite pi/2 = sum of parts
        rest = mp.pi / 2
        for j in range(4):
            part = _round_bits(rest, bits if j < 3 else mant)
            out[f'PIO2_{j}_{P}'], rest = (c_hex(part, fmt), f'{bits if j < 3 else mant} bits'), rest - part
        out[f'TWO_OVER_PI_{P}'] = (c_hex(rnd(2 / mp.pi, fmt), fmt), '')
    cot = 1 / mp.tan(mp.pi / 8)                               # reduction threshold 1/tan(pi/8)
    out['COTPIO8_64'], out['COTPIO8_32'] = (c_hex(cot, 'd'), ''), (c_hex(rnd(cot, 'f'), 'f'), '')
    return out


if __name__ == '__main__':
    for name, (text, note) in constants().items():
        print(f'{name:12s} {text:24s} {note}')
