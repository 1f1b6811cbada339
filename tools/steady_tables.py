#!/usr/bin/env python3
"""Generate the tables of src/theory/steady.c with mpmath (32 digits).

Usage:  python3 tools/steady_tables.py WHAT > /tmp/WHAT.c

WHAT is one of
  series       the five small-argument series tables (ser_perp_shear,
               ser_trans_shear, ser_long_shear, ser_par_bend, ser_perp_bend);
  perp_shear   mid_perp_shear_{re,im,err_re,err_im} and poly_set mid_perp_shear;
  trans_shear  the same for mid_trans_shear;
  long_shear   the same for mid_long_shear;
  par_bend     the same for mid_par_bend;
  perp_bend    the same for mid_perp_bend.

Each run prints C initialisers on stdout; replace the arrays of the same
names in src/theory/steady.c with them (whole arrays, in place: the series
tables before the mid_ tables, each mid_ set as one block ending with its
poly_set).  The middle tables also report their worst relative fit error
(41 points per interval; overall, per part, and in the two end intervals)
on stderr; it must stay well below the 1e-12 contract (the tables so far
hold < 1e-15).  If the ranges or interval counts below change (S_LO,
S_HI, NSI, ...), the matching SHEAR_SMALL / SHEAR_LARGE / BEND_SMALL /
BEND_LARGE in steady.c must change with them (the table sizes come with
the initialisers; NS and NB are SHEAR_NCOEF and BEND_NCOEF); then run
tests/test_steady.

The forms evaluated are those of steady.c's header comment: F_n(z) =
e^z E_n(z) for shear, partial fractions over the roots of x^3 = -i B for
bending; the series tables are the power series of F_n with its log terms,
with powers of i and the ray sums folded in.
"""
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

def F(n, z):
    return mp.exp(z)*mp.expint(n, z)

def shear_val(kind, b):
    z = mp.mpc(0, b)
    if kind == 'perp': return -mp.mpf(9)/16*F(4, z)
    if kind == 'trans': return -mp.mpf(3)/8*F(2, z)
    return -mp.mpf(3)/8*(F(2, z)/2 - F(3, z) + mp.mpf(3)/4*F(4, z))

def bend_val_pf(kind, bb):
    """value by partial fractions; at 32 digits their ~bb^-2 (small bb) and
    ~bb^3 (real part, large bb) cancellations cost < 6 digits."""
    w = [bb*mp.expj(t) for t in (-PI/2, PI/6, 5*PI/6)]
    S = lambda n: sum(wk*F(n, wk) for wk in w)
    if kind == 'par':
        X = mp.mpf(15)/8*S(6)/mp.mpf(bb)**3
    else:
        X = (mp.mpf(3)/4*S(4) + 3*S(5) + mp.mpf(15)/4*S(6))/mp.mpf(bb)**3
    return 1j*X


mp.mp.dps = 32
out = []
def arr(name, vals, per=3):
    out.append('static const double %s[%d] = {' % (name, len(vals)))
    for i in range(0, len(vals), per):
        out.append('\t' + ' '.join('%.17g,' % float(v) for v in vals[i:i+per]))
    out.append('};')

def series(name, rows):
    out.append('static const double %s[%d][4] = {' % (name, len(rows)))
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
        tc = mp.taylor(lambda x: mp.chebyt(m, x), 0, m) if m else [mp.mpf(1)]
        for i, t in enumerate(tc):
            mono[i] += c*t
    return mono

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
    out.append('static const poly_set %s = {\n\t%.17g, %.17g, 1 / %.17g, %d, %d,\n\t%s_re, %s_im, %s_err_re, %s_err_im\n};'
               % (name, float(t0), float(h), float(h), nint, N, name, name, name, name))

WHATS = ('series', 'perp_shear', 'trans_shear', 'long_shear', 'par_bend',
         'perp_bend')
if len(sys.argv) != 2 or sys.argv[1] not in WHATS:
    sys.exit('usage: %s {%s}' % (sys.argv[0], ','.join(WHATS)))
which = sys.argv[1]
if which == 'series':
    JS, JB = 28, 36
    F3 = mp.mpf(3)
    series('ser_perp_shear', shear_series_table([4], [-9/mp.mpf(16)], JS))
    series('ser_trans_shear', shear_series_table([2], [-F3/8], JS))
    series('ser_long_shear', shear_series_table([2,3,4], [-F3/16, F3/8, -9/mp.mpf(32)], JS))
    series('ser_par_bend', bend_series_table([6], [15/mp.mpf(8)], JB))
    series('ser_perp_bend', bend_series_table([4,5,6], [F3/4, 3, 15/mp.mpf(4)], JB))
else:
    # coefficients per interval and intervals: shear 0.03..250 in widths
    # 0.5 of log b, bending 0.1..70 in widths 0.25 (steady.c's SHEAR_SMALL,
    # SHEAR_LARGE, BEND_SMALL, BEND_LARGE)
    NS, NSI, NB, NBI = 17, 18, 20, 26
    S_LO, S_HI, B_LO, B_HI = mp.mpf(3)/100, 250, mp.mpf(1)/10, 70
    if which == 'perp_shear':
        table('mid_perp_shear', lambda b: shear_val('perp', b), mp.log(S_LO), mp.log(S_HI), NSI, NS)
    if which == 'trans_shear':
        table('mid_trans_shear', lambda b: shear_val('trans', b), mp.log(S_LO), mp.log(S_HI), NSI, NS)
    if which == 'long_shear':
        table('mid_long_shear', lambda b: shear_val('long', b), mp.log(S_LO), mp.log(S_HI), NSI, NS)
    if which == 'par_bend':
        table('mid_par_bend', lambda b: bend_val_pf('par', b), mp.log(B_LO), mp.log(B_HI), NBI, NB)
    if which == 'perp_bend':
        table('mid_perp_bend', lambda b: bend_val_pf('perp', b), mp.log(B_LO), mp.log(B_HI), NBI, NB)
print('\n'.join(out))
