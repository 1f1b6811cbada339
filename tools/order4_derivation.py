#!/usr/bin/env python3
"""Derivation of the eps^4 term of src/theory/order.h (sympy; a minute or two;
ORDER4_CACHE=FILE keeps the solved kernels between runs).

The second reflection: the point force F at x0 = (0, 0, z0) above the
membrane (z = 0) has the reflected flow u*(x) = R(x, x0) F (R: the
membrane-reflected Green's function of
tools/reflected_green.py, from the seed's equations).  A rigid,
force- and torque-free sphere of radius R in the strain E = sym grad u*
(x0) exerts on the fluid the force dipole (Faxen's second law, leading
order)
    S = -(20/3) pi eta R^3 E,
whose reflected flow at the sphere,
    u**_i(x0) = d/dy_k R_ij(x0, y) S_jk |_{y = x0},
is the velocity the eps^4 term adds (Faxen's first law, leading order).
In the plane-wave representation R(x, y) = int d^2q/(2 pi)^2
e^{i q.(rho_x - rho_y)} R^(q; z, y_z), a field-point horizontal
derivative is i q_m, a source-point one -i q_m, the vertical ones d/dz
and d/dz0.  So the term is a sum of products of two integrals over q,
each over first order's kernels; this prints them per mu0 eps^4 as
    sum c (int_0^inf a(x) e^{-2x} k_K(x) dx) (int_0^inf b(y) e^{-2y} k_K'(y) dy)
with the kernels
    area  kS = 2x/(2x + i beta),   shear (transverse) kT = x/(x + i beta_t/2),
    bend  kB = x^3/(x^3 + i B),    B = beta_b^3/8,
and the hard-wall values (all kernels 1).
"""
import itertools
import os

import sympy as sp

from reflected_green import q, eta, z, a, a_s, ab3, x, b, bt, B, I, \
    moduli_in_groups, reflected_green

z0, Rs = sp.symbols('z0 R', positive=True)
Rzz, Rzl, Rtt, Rlz, Rll = reflected_green(z0, os.environ.get('ORDER4_CACHE'))

# The kernels at z = z0 and their field (d/dz) and source (d/dz0)
# derivatives, each simplified once; the tensor algebra runs on symbols.
base = {'ll': Rll, 'tt': Rtt, 'zz': Rzz, 'lz': Rlz, 'zl': Rzl}
val = {}
for k, e in base.items():
    for tag, de in (('', e), ('_z', sp.diff(e, z)), ('_z0', sp.diff(e, z0))):
        val[sp.Symbol('R' + k + tag)] = sp.simplify(de.subs(z, z0))
C, S = sp.symbols('C S')   # cos phi, sin phi of q
l, t, ez = sp.Matrix([C, S, 0]), sp.Matrix([-S, C, 0]), sp.Matrix([0, 0, 1])


def tensor(tag):
    Rs_ = {k: sp.Symbol('R' + k + tag) for k in base}
    return (Rs_['ll'] * l * l.T + Rs_['tt'] * t * t.T + Rs_['zz'] * ez * ez.T
            + Rs_['lz'] * l * ez.T + Rs_['zl'] * ez * l.T)


G0, Gz, Gz0 = tensor(''), tensor('_z'), tensor('_z0')
qv = [q * C, q * S]


def field_derivative(m, i, j):
    return I * qv[m] * G0[i, j] if m < 2 else Gz[i, j]


def source_derivative(k, i, j):
    return -I * qv[k] * G0[i, j] if k < 2 else Gz0[i, j]


def angle_average(e):
    """<e> over phi for e polynomial in C, S."""
    out = 0
    for (a_, b_), coef in sp.Poly(sp.expand(e), C, S).terms():
        if a_ % 2 or b_ % 2:
            continue
        out += coef * sp.factorial2(a_ - 1) * sp.factorial2(b_ - 1) / sp.factorial2(a_ + b_)
    return out


groups = moduli_in_groups(z0)
dens = (('area', b, b - 2 * I * x, 2 * I * x, 2 * x / (2 * x + I * b)),
        ('trans', bt, bt / 2 - I * x, 2 * I * x, x / (x + I * bt / 2)),
        ('bend', B, B - I * x**3, I * x**3, x**3 / (x**3 + I * B)))


def by_kernel(e):
    """e = sum_K w_K(x) k_K(x): the hard-wall weight w_K of each kernel
    (the reflected field is linear in each kernel: the normal and the
    tangential responses of the membrane do not feed each other)."""
    e = sp.cancel(sp.together(e))
    out, rest = {}, e
    for name, var, den, root, kern in dens:
        if not e.has(var):
            continue
        cK = sp.cancel(sp.cancel(e * den).subs(var, root))
        rest = rest - cK / den
        out[name] = sp.factor(sp.cancel(cK / den.subs(var, 0)))
    assert sp.cancel(sp.together(rest)) == 0, rest
    return out


def kernel_form(e):
    """One kernel symbol's value at z = z0 as q-integrand per dx in x =
    q z0 (times eta z0^2 e^{2x}, the factor q/(2 pi) of radial and one
    power of q included per unit of the caller's q-power), by kernel."""
    e = (e * q).subs(groups).subs(q, x / z0) / z0
    e = sp.expand(e).subs(sp.exp(-2 * x), 1)
    assert not e.has(sp.exp), e
    return by_kernel(e)


forms = {}
for k_, v_ in val.items():
    forms[k_] = kernel_form(v_)
print('kernel forms done', flush=True)


def radial(e):
    """int d^2q/(2 pi)^2 e = (1/(2 pi)) int q dq <e>, as {kernel: weight
    of x per dx, times e^{2x}}; e is linear in the kernel symbols with
    coefficients polynomial in q."""
    e = sp.expand(angle_average(e))
    out = {}
    for sym in val:
        c_ = e.coeff(sym)
        if c_ == 0:
            continue
        c_ = c_.subs(q, x / z0) / (2 * sp.pi)
        for kname, w in forms[sym].items():
            out[kname] = out.get(kname, 0) + c_ * w
    rest = e.subs({s_: 0 for s_ in val})
    assert rest == 0, rest
    # per 1/(eta z0^2): dimensionless weights
    return {k_: sp.factor(sp.cancel(v_ * eta * z0**2)) for k_, v_ in out.items()
            if sp.cancel(v_) != 0}


def wall(w):
    return sp.integrate(w * sp.exp(-2 * x), (x, 0, sp.oo))


for dirname, F in (('par', sp.Matrix([1, 0, 0])), ('perp', sp.Matrix([0, 0, 1]))):
    # strain of u* at x0: A_mn = d_m u*_n, as {kernel: weight}
    A = [[radial(sum(field_derivative(m, n, j) * F[j] for j in range(3)))
          for n in range(3)] for m in range(3)]
    # Delta mu/mu0 = 6 pi eta R u**.F, u**.F = sum_jk F_i d_k R_ij S_jk,
    # S = -(20/3) pi eta R^3 E, both integrals per 1/(eta z0^2):
    # -40 pi^2 eps^4 sum_jk E_jk D_jk
    res = []
    for j, k in itertools.product(range(3), range(3)):
        Ejk = {}
        for src_ in (A[j][k], A[k][j]):
            for kn, w in src_.items():
                Ejk[kn] = Ejk.get(kn, 0) + w / 2
        Ejk = {kn: sp.factor(w) for kn, w in Ejk.items() if sp.cancel(w) != 0}
        if not Ejk:
            continue
        D = radial(sum(F[i] * source_derivative(k, i, j) for i in range(3)))
        for (k1, w1), (k2, w2) in itertools.product(Ejk.items(), D.items()):
            res.append((k1, k2, -40 * sp.pi**2, w1, w2))
    total = 0
    print('== %s, per mu0 eps^4:' % dirname, flush=True)
    for k1, k2, c_, w1, w2 in res:
        v = sp.nsimplify(sp.simplify(c_ * wall(w1) * wall(w2)))
        total += v
        print('  %s x %s: c = %s, a(x) = %s, b(y) = %s, wall %s'
              % (k1, k2, c_, w1, w2, v), flush=True)
    print('  hard wall total', sp.nsimplify(sp.simplify(total)), flush=True)
    # every pair's weights are those of one factor per direction: par
    # E = D/2 = (1/(16 pi)) int e^{-2x} [x (x-1)^2 kS + x kT + x^3 kB],
    # so the term is -(5/16) eps^4 I^2; perp (1/(16 pi)) J twice and
    # (1/(8 pi)) J, J = int e^{-2x} [x^2 (x-1) kS + x^2 (x+1) kB], so
    # -(15/16) eps^4 J^2 (order.c's rows).
    I_ = {'area': x * (x - 1)**2, 'trans': x, 'bend': x**3} if dirname == 'par' \
        else {'area': x**2 * (x - 1), 'bend': x**2 * (x + 1)}
    cI = sp.Rational(-5, 16) if dirname == 'par' else sp.Rational(-15, 16)
    kx = lambda k_: sp.Symbol('kx_' + k_)
    ky = lambda k_: sp.Symbol('ky_' + k_)
    y_ = sp.Symbol('y')
    check = sum(cI * I_[k1] * kx(k1) * I_[k2].subs(x, y_) * ky(k2) for k1 in I_ for k2 in I_)
    got = sum(c_ * w1 * kx(k1) * w2.subs(x, y_) * ky(k2) for k1, k2, c_, w1, w2 in res)
    print('  as c I^2 with c = %s:' % cI, sp.simplify(got - check) == 0, flush=True)
