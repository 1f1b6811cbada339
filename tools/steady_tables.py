#!/usr/bin/env python3
"""Generate src/theory/steady_tables.c, the tables of steady.c, with mpmath.

Usage:  python3 tools/steady_tables.py [OUTPUT.c | -]

writes the whole file (default: standard output): the five small-argument
series tables (mob_steady_ser_perp_shear, ..._trans_shear, ..._long_shear,
..._par_bend, ..._perp_bend) and the five middle-range piecewise
polynomials (mob_steady_mid_*, each with its static _re, _im, _err_re and
_err_im arrays), declared in src/theory/steady_tables.h.  Commit the file
as written; tests/steady_tables.sh (make check) regenerates it and fails
on any difference.

The middle tables report their worst relative fit error (41 points per
interval; overall, per part, and in the two end intervals) on stderr; it
must stay well below the 1e-12 contract (the tables so far hold < 1e-15).
If the ranges or interval counts below change (S_LO, S_HI, NSI, ...), the
matching SHEAR_SMALL / SHEAR_LARGE / BEND_SMALL / BEND_LARGE in steady.c
and the sizes in steady_tables.h must change with them; then run
tests/test_steady.

Values are computed at 60 digits so that every printed double, down to
the ~1e-30 highest-order coefficients, is the same at any higher
precision (checked against 76 digits): the file depends on the formulas,
not on the mpmath version.

The forms evaluated are those of steady.c's header comment: F_n(z) =
e^z E_n(z) for shear, partial fractions over the roots of x^3 = -i B for
bending; the series tables are the power series of F_n with its log terms,
with powers of i and the ray sums folded in.
"""
import os
import sys
import mpmath as mp
PI = mp.pi

def fn_coefs(n, J):
    """F_n(z) = sum c_j z^j + log z sum d_j z^j, j < J (recurrence of steady.c)."""
    c = [mp.mpf(0)]*J; d = [mp.mpf(0)]*J
    # c_{n-1}: A&S 5.1.12 times e^z
    psi = mp.digamma(n)
    cmid = sum(-(-1)**k/((k-n+1)*mp.factorial(k))/mp.factorial(n-1-k) for k in range(n-1)) \
        + (-1)**(n-1)*psi/mp.factorial(n-1)
    for j in range(J):
        if j == 0:
            c[0] = mp.mpf(1)/(n-1)
        elif j < n-1:
            c[j] = c[j-1]/(j-n+1)
        elif j == n-1:
            d[j] = c[j-1]; c[j] = cmid
        else:
            d[j] = d[j-1]/(j-n+1); c[j] = (c[j-1]-d[j])/(j-n+1)
    return c, d

def combo(ns, wts, J):
    C = [mp.mpf(0)]*J; D = [mp.mpf(0)]*J
    for n, w in zip(ns, wts):
        c, d = fn_coefs(n, J)
        for j in range(J):
            C[j] += w*c[j]; D[j] += w*d[j]
    return C, D

def shear_series_table(ns, wts, J):
    C, D = combo(ns, wts, J)
    rows = []
    for j in range(J):
        u, l, v = C[j], D[j], D[j]*PI/2   # i^j (C + D L + i D pi/2)
        q = j % 4
        if q == 0: rows.append((u, l, v, 0))
        elif q == 1: rows.append((-v, 0, u, l))
        elif q == 2: rows.append((-u, -l, -v, 0))
        else: rows.append((v, 0, -u, -l))
    return rows   # (re_a, re_b, im_a, im_b): part = sum b^j (a + b_ L)

def bend_series_table(ns, wts, J):
    C, D = combo(ns, wts, J)
    th = [-PI/2, PI/6, 5*PI/6]
    rows = []
    for j in range(2, J):
        p = j + 1
        s = mp.mpc(0) if p % 3 else 3*mp.mpc(0, 1)**(p//3)  # exact
        t_ = sum(t*mp.expj(p*t) for t in th)
        ra = C[j]*s.real - D[j]*t_.imag
        rb = D[j]*s.real
        ia = C[j]*s.imag + D[j]*t_.real
        ib = D[j]*s.imag
        rows.append((ra, rb, ia, ib))
    return rows   # X = sum_{j>=2} bb^{j-2} (...)

def F_upto(n, z):
    """[F_1(z), ..., F_n(z)] from F_1 = e^z E_1(z) by F_{k+1} = (1 - z F_k)/k
    (A&S 5.1.14), with 12 guard digits: the recurrence loses up to ~5
    digits at |z| = 250, and mpmath's e1 is ~100x faster than expint(n, z)."""
    with mp.extradps(12):
        f = [mp.exp(z)*mp.e1(z)]
        for k in range(1, n):
            f.append((1 - z*f[-1])/k)
    return [+v for v in f]

def shear_val(kind, b):
    f = F_upto(4, mp.mpc(0, b))
    if kind == 'perp': return -mp.mpf(9)/16*f[3]
    if kind == 'trans': return -mp.mpf(3)/8*f[1]
    return -mp.mpf(3)/8*(f[1]/2 - f[2] + mp.mpf(3)/4*f[3])

def bend_val_pf(kind, bb):
    """value by partial fractions; at 32 digits their ~bb^-2 (small bb) and
    ~bb^3 (real part, large bb) cancellations cost < 6 digits."""
    w = [bb*mp.expj(t) for t in (-PI/2, PI/6, 5*PI/6)]
    f = [F_upto(6, wk) for wk in w]
    S = lambda n: sum(wk*fk[n-1] for wk, fk in zip(w, f))
    if kind == 'par':
        X = mp.mpf(15)/8*S(6)/mp.mpf(bb)**3
    else:
        X = (mp.mpf(3)/4*S(4) + 3*S(5) + mp.mpf(15)/4*S(6))/mp.mpf(bb)**3
    return 1j*X


mp.mp.dps = 60
out = []
def arr(name, vals, per=3):
    out.append('static const double %s[%d] = {' % (name, len(vals)))
    for i in range(0, len(vals), per):
        out.append('\t' + ' '.join('%.17g,' % float(v) for v in vals[i:i+per]))
    out.append('};')

def series(name, rows):
    out.append('const double mob_steady_%s[%d][4] = {' % (name, len(rows)))
    for r in rows:
        out.append('\t{ ' + ', '.join('%.17g' % float(v) for v in r) + ' },')
    out.append('};')

def mono_fit(vals_at, a, b, N):
    """Power-basis coefficients in x in [-1,1] of the degree N-1 interpolant
    at Chebyshev nodes (via Chebyshev coefficients)."""
    xs = [mp.cos(mp.pi*(k+mp.mpf(1)/2)/N) for k in range(N)]
    vals = [vals_at((a+b)/2 + (b-a)/2*x) for x in xs]
    co = []
    for m in range(N):
        co.append(sum(vals[k]*mp.cos(mp.pi*m*(k+mp.mpf(1)/2)/N) for k in range(N))*2/N)
    co[0] /= 2
    mono = [mp.mpc(0)]*N
    for m, c in enumerate(co):
        for i, t in enumerate(cheb_power(m)):
            mono[i] += c*t
    return mono

_cheb = [[1], [0, 1]]
def cheb_power(m):
    """Integer power-basis coefficients of T_m (T_{m+1} = 2x T_m - T_{m-1})."""
    while len(_cheb) <= m:
        a, b = _cheb[-1], _cheb[-2]
        _cheb.append([(2*a[i-1] if i else 0) - (b[i] if i < len(b) else 0)
                      for i in range(len(a) + 1)])
    return _cheb[m]

def mono_eval(co, x):
    return sum(c*x**i for i, c in enumerate(co))

def table(name, f, t0, t1, nint, N):
    h = (t1 - t0)/nint
    re, im, ere, eim = [], [], [], []
    worst = [[0, 0] for i in range(nint)]   # per interval: re, im
    eps = mp.mpf(2)**-52
    for i in range(nint):
        a, b = t0 + i*h, t0 + (i+1)*h
        mono = mono_fit(lambda t: f(mp.exp(t)), a, b, N)
        cr = [mp.mpf(float(c.real)) for c in mono]; ci = [mp.mpf(float(c.imag)) for c in mono]
        mr = mi = 0
        for k in range(41):
            x = -1 + mp.mpf(2)*k/40
            v = f(mp.exp((a+b)/2 + (b-a)/2*x))
            er = abs(mono_eval(cr, x) - v.real); ei = abs(mono_eval(ci, x) - v.imag)
            mr = max(mr, er); mi = max(mi, ei)
            worst[i] = [max(worst[i][0], er/abs(v.real)),
                        max(worst[i][1], ei/abs(v.imag))]
        ere.append(4*mr + 3*eps*sum(abs(c) for c in cr)); eim.append(4*mi + 3*eps*sum(abs(c) for c in ci))
        re += cr; im += ci
    w = lambda ivs, k: float(max(worst[i][k] for i in ivs))
    ends = (0, nint - 1)
    sys.stderr.write('%s: worst rel fit error %.3g (real %.3g, imaginary %.3g;'
                     ' end intervals: real %.3g, imaginary %.3g)\n'
                     % (name, max(w(range(nint), 0), w(range(nint), 1)),
                        w(range(nint), 0), w(range(nint), 1), w(ends, 0), w(ends, 1)))
    arr(name + '_re', re); arr(name + '_im', im)
    arr(name + '_err_re', ere); arr(name + '_err_im', eim)
    out.append('const mob_steady_poly mob_steady_%s = {\n\t%.17g, %.17g, 1 / %.17g, %d, %d,\n\t%s_re, %s_im, %s_err_re, %s_err_im\n};'
               % (name, float(t0), float(h), float(h), nint, N, name, name, name, name))

HEAD = """\
/* steady_tables.c - the tables of steady.c: for each steady membrane part
 * the small-argument series and the middle-range piecewise polynomials.
 *
 * GENERATED by tools/steady_tables.py (mpmath, %d digits): do not edit.
 * Regenerate with  python3 tools/steady_tables.py src/theory/steady_tables.c
 * (tests/steady_tables.sh, run by make check, regenerates and compares).
 * Series rows: { re_a, re_b, im_a, im_b }, part = sum_j x^j (a_j + b_j
 * log x); shear x = b; bending x = bb, row j holds bb^j of X, value = i X.
 */
#include "steady_tables.h"

""" % mp.mp.dps

# Sizes shared with steady_tables.h (MOB_STEADY_SHEAR_ROWS, ..._BEND_NCOEF)
# and ranges with steady.c (SHEAR_SMALL, SHEAR_LARGE, BEND_SMALL,
# BEND_LARGE): shear 0.03..250 in widths 0.5 of log b, bending 0.1..70 in
# widths 0.25.
JS, JB = 28, 36
NS, NSI, NB, NBI = 17, 18, 20, 26
S_LO, S_HI, B_LO, B_HI = mp.mpf(3)/100, 250, mp.mpf(1)/10, 70

def all_tables():
    F3 = mp.mpf(3)
    series('ser_perp_shear', shear_series_table([4], [-9/mp.mpf(16)], JS))
    series('ser_trans_shear', shear_series_table([2], [-F3/8], JS))
    series('ser_long_shear', shear_series_table([2,3,4], [-F3/16, F3/8, -9/mp.mpf(32)], JS))
    series('ser_par_bend', bend_series_table([6], [15/mp.mpf(8)], JB))
    series('ser_perp_bend', bend_series_table([4,5,6], [F3/4, 3, 15/mp.mpf(4)], JB))
    for kind in ('perp', 'trans', 'long'):
        table('mid_%s_shear' % kind, lambda b: shear_val(kind, b),
              mp.log(S_LO), mp.log(S_HI), NSI, NS)
    for kind in ('par', 'perp'):
        table('mid_%s_bend' % kind, lambda b: bend_val_pf(kind, b),
              mp.log(B_LO), mp.log(B_HI), NBI, NB)

def write(path):
    """The whole file to path (through a temporary file and a rename, so
    a failed run leaves the old one) or to stdout for '-'."""
    text = HEAD + '\n'.join(out) + '\n'
    if path == '-':
        sys.stdout.write(text)
        return
    tmp = path + '.tmp'
    with open(tmp, 'w') as f:
        f.write(text)
    os.replace(tmp, path)

if len(sys.argv) > 2 or (len(sys.argv) == 2 and sys.argv[1].startswith('-')
                         and sys.argv[1] != '-'):
    sys.exit('usage: %s [OUTPUT.c | -]   (default: standard output)' % sys.argv[0])
all_tables()
write(sys.argv[1] if len(sys.argv) == 2 else '-')
