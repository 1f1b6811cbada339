#!/usr/bin/env python3
"""Derivation of src/theory/exact.h (sympy; ~7 minutes of CPU).

1. The membrane-reflected Green's function for a source at height h and a
   field point at z (both above the membrane at z = 0), plane wave q along
   l, from the seed's equations (tools/reflected_green.py), written in
   the first-order kernels kA = 2x/(2x + i beta), kB = x^3/(x^3 + i B),
   kT = 2x/(2x + i beta_t): it is linear in them with no remainder, and
   each kernel's coefficient is rank one, c_k o_k(z) (x) p_k(h)
   (exact.h).  A tension adds alpha_t q^4 to the normal jump's
   alpha_b3 q^6 (tension.h: kb q^4 -> kb q^4 + tension q^2): the result
   is the same in kB = X/(X + i), X = alpha_b3 q^3 + alpha_t q, with no
   alpha_t left, so tension changes K_B alone.  alpha and alpha_s are
   unrestricted complex symbols, so surface viscosity (complex moduli)
   changes K_A and K_T alone (the last lines check the kernels' forms).
2. The free-space single layer on the unit sphere (eta = 1) on the
   radial/gradient harmonics of degree l: interior and exterior Lamb
   solutions, velocity continuous, traction jump -f.
"""
import functools

import sympy as sp

import reflected_green as green
# The Green's function's names, importable from here as before
from reflected_green import q, eta, z, a, a_s, ab3, at, I, reflected

h = sp.symbols('h', positive=True)
between = functools.partial(green.between, h=h)
v_z = functools.partial(green.v_z, h=h, tension=True)
v_t = functools.partial(green.v_t, h=h)
Rzz, Rzl, Rtt, Rlz, Rll = green.reflected_green(h, tension=True)
kA, kB, kT = sp.symbols('kA kB kT')
sub = {a: I * kA / (q * (1 - kA)), ab3: I * kB / (q**3 * (1 - kB)) - at / q**2,
       a_s: 2 * I * kT / (q * (1 - kT))}
for key, R in {'zz': Rzz, 'zl': Rzl, 'lz': Rlz, 'll': Rll, 'tt': Rtt}.items():
    e = sp.expand(sp.cancel(sp.together(sp.simplify(
        (R * sp.exp(q * (z + h)) * eta).subs(sub)))))
    print('G_%s e^{q(z+h)}:' % key,
          ' + '.join('%s (%s)' % (k, sp.factor(sp.diff(e, k))) for k in (kA, kB, kT)
                     if sp.diff(e, k) != 0),
          '| remainder', sp.simplify(e.subs({kA: 0, kB: 0, kT: 0})),
          '| tension left:', e.has(at))

r, mu = sp.symbols('r mu', positive=True)
l = sp.symbols('l', positive=True, integer=True)


def lamb(n, P, Q):
    """U_r, U_psi, t_r, t_psi at r = 1 of Lamb's solution with p = P r^n Y,
    Phi = Q r^n Y (n = l inside, -l-1 outside)."""
    c1 = (n + 3) / (2 * mu * (n + 1) * (2 * n + 3))
    c2 = -n / (mu * (n + 1) * (2 * n + 3))
    Ur = Q * n * r**(n - 1) + P * (c1 * n + c2) * r**(n + 1)
    Up = Q * r**(n - 1) + P * c1 * r**(n + 1)
    tr = -P * r**n + 2 * mu * sp.diff(Ur, r)
    tp = mu * (r * sp.diff(Up / r, r) + Ur / r)
    return [sp.simplify(e.subs(r, 1)) for e in (Ur, Up, tr, tp)]


Pi, Qi, Po, Qo, fr, fp = sp.symbols('Pi Qi Po Qo fr fp')
i_, o_ = lamb(l, Pi, Qi), lamb(-l - 1, Po, Qo)
sol = sp.solve([i_[0] - o_[0], i_[1] - o_[1], o_[2] - i_[2] + fr, o_[3] - i_[3] + fp],
               [Pi, Qi, Po, Qo], dict=True)[0]
ur, up = sp.simplify(i_[0].subs(sol)), sp.simplify(i_[1].subs(sol))
M = sp.Matrix([[sp.factor(sp.diff(u, f)) for f in (fr, fp)] for u in (ur, up)])
print('single layer (u_r, u_psi) per (f_r, f_psi):', M)
print('l = 1, uniform traction:', sp.simplify(M.subs(l, 1) * sp.Matrix([1, 1])))

# The kernels in the groups of exact.h (x = q h, R = eta = 1): alpha =
# (ks + ka)/(6 omega), alpha_s = ks/(3 omega), alpha_b3 = kb/(4 omega),
# alpha_t = tension/(4 omega); Kelvin-Voigt moduli k + i omega eta_s make
# 1/beta = 1/beta_el + i/beta_va (viscous.h).  Passivity per kernel: the
# membrane's dissipation is Re(1/K - 1) >= 0 (0: elastic, lossless); for
# K_A it is Re(i beta)/(2x) = -Im(beta)/(2x), >= 0 exactly when beta lies
# in the lower half plane (viscous.h's fourth quadrant), and the pole
# x = -i beta/2 then has arg in [-pi, -pi/2]: off the strip |arg x| < pi/6
# of the ln q rule.  K_B's X is real and > 0 (lossless), its poles
# X(x) = -i at arg in [-pi/2, -pi/6] (tension.h).
x, bre, bim, kb_, ten, w = sp.symbols('x b_re b_im k_b sigma omega', positive=True)
beta = bre - I * bim
KA = 2 * x / (2 * x + I * beta)
print('K_A: Re(1/K - 1) =', sp.simplify(sp.re(sp.expand(1 / KA - 1))))
X = (kb_ * (x / h)**3 + ten * x / h) / (4 * w)
print('K_B = X/(X + i): X =', sp.expand(X), '= 8x^3/beta_b^3 + 2x/beta_n:',
      sp.simplify(X - (8 * x**3 / (2 * h * (4 * w / kb_)**sp.Rational(1, 3))**3
                      + 2 * x * ten / (8 * h * w))) == 0)
print('alpha of K_A (2h/beta):', sp.simplify((I * KA / (q * (1 - KA))).subs(x, q * h)))
