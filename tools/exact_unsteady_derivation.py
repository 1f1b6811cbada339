#!/usr/bin/env python3
"""Derivation of src/theory/exact_unsteady.h (sympy; about a minute).

Units R = eta = 1, e^{+i omega t}: alpha^2 u = -grad p + lap u,
alpha = lambda sqrt(i).  Fields of degree l: p = -alpha^2 phi with
phi = r^n Y (n = l inside, -l-1 outside) and the vortical curl curl (x psi),
psi = g(r) Y, g = i_l(alpha r)/i_l(alpha) inside, k_l(alpha r)/k_l(alpha)
outside, so g(1) = 1 and g'(1) = l + a (inside, a = alpha i_{l+1}/i_l) or
l - b (outside, b = alpha k_{l+1}/k_l); g'' from the modified spherical
Bessel equation.  (u_r, u_psi) are the coefficients of Y r^ and r grad Y,
as in tools/exact_derivation.py's single layer, which this reduces to at
alpha = 0.

1. The single layer: velocity continuous at r = 1, traction jump -f; the
   2 x 2 block in exact.h's normalised harmonics, then in the regular
   ratios at = a/alpha^2, bt = (b - 2l - 1)/alpha^2 (exact_unsteady.h).
2. Its steady limit (at = 1/(2l+3), bt = 1/(2l-1)) is exact.h's block.
3. The free sphere at l = 1: the translation mode (1, sqrt 2) solved,
   less the displaced fluid's traction alpha^2 on the radial coefficient,
   is Stokes' 1 + alpha + alpha^2/9 (checked at three alphas to 30
   digits; with i_1, k_1 in closed form).
4. The free Stokeslet per plane wave in the regular basis E = e^{-qz},
   W = (e^{-rz} - e^{-qz})/(r - q) (W(0) = 0, W' = -1, W^(2) = r + q,
   W^(3) = -(r^2 + rq + q^2)): the jumps of u_z^(2) and u_z^(3) at the source
   are i q F_l and q^2 F_z as in tools/exact_derivation.py (they are the
   tangential traction's and the pressure's, and hold with inertia).
   The membrane's 4 x 4 system (exact_unsteady.h) is solved per q in C:
   sympy's symbolic solve of it with q, r and the three moduli free did
   not finish in 5 minutes; its alpha = 0 limit and its first-order
   integral are the checks (tests/test_exact_unsteady.c).
"""
import sympy as sp

r = sp.symbols('r', positive=True)
l = sp.symbols('l', positive=True, integer=True)
al, A, B, at, bt = sp.symbols('alpha a b at bt')
L1 = l * (l + 1)


def at_one(n, P, Q, d):
    """(u_r, u_psi, t_r, t_psi) at r = 1 of phi = P r^n Y, psi = Q g Y."""
    g = sp.Function('g')
    Ur = n * r**(n - 1) * P + L1 * g(r) / r * Q
    Up = r**(n - 1) * P + (g(r) / r + sp.diff(g(r), r)) * Q
    p = -al**2 * P * r**n
    tr = -p + 2 * sp.diff(Ur, r)
    tp = r * sp.diff(Up / r, r) + Ur / r
    g2 = -2 * d + al**2 + L1
    out = []
    for e in (Ur, Up, tr, tp):
        e = e.subs(sp.Derivative(g(r), (r, 2)), g2)
        e = e.subs(sp.Derivative(g(r), r), d).subs(g(r), 1).subs(r, 1)
        out.append(sp.simplify(e))
    return out


Pi, Qi, Po, Qo, fr, fp = sp.symbols('Pi Qi Po Qo fr fp')
i_, o_ = at_one(l, Pi, Qi, l + A), at_one(-l - 1, Po, Qo, l - B)
sol = sp.solve([i_[0] - o_[0], i_[1] - o_[1], o_[2] - i_[2] + fr,
                o_[3] - i_[3] + fp], [Pi, Qi, Po, Qo], dict=True)[0]
ur, up = sp.simplify(i_[0].subs(sol)), sp.simplify(i_[1].subs(sol))
M = sp.Matrix([[sp.diff(u, f) for f in (fr, fp)] for u in (ur, up)])
rt = sp.sqrt(L1)
D = sp.Matrix([[M[0, 0], M[0, 1] / rt], [rt * M[1, 0], M[1, 1]]])
Dn = D.subs({A: al**2 * at, B: 2 * l + 1 + al**2 * bt}).applyfunc(
    lambda e: sp.factor(sp.simplify(e)))
print('1. single layer in (at, bt):')
for i, j in ((0, 0), (0, 1), (1, 0), (1, 1)):
    print('  D%d%d =' % (i, j), Dn[i, j])
print('   toroidal: continuity and the jump of r (g/r)\' give 1/(a + b)')

Ds = sp.Matrix([[2 * L1, 3 * rt], [3 * rt, 2 * L1 + 3]]) / (
    (2 * l - 1) * (2 * l + 1) * (2 * l + 3))
print('2. steady limit - exact.h:', (Dn.subs({al: 0, at: 1 / (2 * l + 3),
      bt: 1 / (2 * l - 1)}) - Ds).applyfunc(sp.simplify))

x = al
i1 = (x * sp.cosh(x) - sp.sinh(x)) / x**2
i2 = sp.sinh(x) / x - 3 * i1 / x
D1 = D.subs(l, 1).subs({A: x * i2 / i1, B: 3 + x**2 / (1 + x)})
u = sp.Matrix([1, sp.sqrt(2)])
for v in (sp.Rational(1, 3), 2, 7):
    v = v * sp.sqrt(sp.I)
    Dv = D1.subs(x, v).evalf(40)
    Z = (u.T * Dv.inv() * u)[0] - v**2
    print('3. l = 1, alpha = %s: 2/9 Z - (1 + alpha + alpha^2/9) = %s' % (
        sp.N(v, 6), sp.N(2 * Z / 9 - (1 + v + v**2 / 9), 5)))

q = sp.symbols('q', positive=True)
rr = sp.symbols('r')
Wd = [0, -1, rr + q, -(rr**2 + rr * q + q**2)]
Wm = [0, 1, rr + q, rr**2 + rr * q + q**2]           # W(-z)
Em, Ep = [1, -q, q**2, -q**3], [1, q, q**2, q**3]
c1, c2, d1, d2, Fz, Fl = sp.symbols('c1 c2 d1 d2 Fz Fl')
jump = [0, 0, sp.I * q * Fl, q**2 * Fz]
s1 = sp.solve([d1 * Em[n] + d2 * Wd[n] - c1 * Ep[n] - c2 * Wm[n] - jump[n]
               for n in range(4)], [c1, c2, d1, d2], dict=True)[0]
print('4. free Stokeslet below the source: c1 =', sp.factor(s1[c1]),
      ' c2 =', sp.factor(s1[c2]))
