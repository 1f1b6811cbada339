#!/usr/bin/env python3
"""Derivation of src/theory/rotation.h (sympy; a few minutes).

The steady Stokes Green's function above a membrane at z = 0 in 2D
Fourier space (q along the longitudinal direction l, t transverse), from
the seed paper's equations (tools/reflected_green.py, with the force at
h = z0).  Its reflected part (minus the same with no membrane) gives

  translation (check: DESIGN.md section 3)
    par  (1/(4 pi)) int q (G_tt + G_ll) dq,  perp (1/(2 pi)) int q G_zz dq
  rotation about y (axis par)
    (1/(16 pi)) int q [d_z d_z0 (G_tt + G_ll) + i q d_z G_lz
                       - i q d_z0 G_zl + q^2 G_zz] dq
  rotation about z (axis perp)   (1/(8 pi)) int q^3 G_tt dq
  coupling Omega_y per F_x      (1/(8 pi)) int q [d_z (G_tt + G_ll) - i q G_zl] dq
all at z = z0, and prints each as sum_k i P_k(x)/D_k with x = q z0,
D_l = beta - 2 i x, D_t = beta_t/2 - i x, D_b = B - i x^3 (B = beta_b^3/8),
per mu0 eps (translation), mu0^r eps^3, eps^2/(8 pi eta R^2).
"""
import sympy as sp

from reflected_green import q, eta, z, a, a_s, ab3, x, b, bt, B, I, \
    moduli_in_groups, reflected_green

z0 = sp.symbols('z0', positive=True)
Rzz, Rzl, Rtt, Rlz, Rll = reflected_green(z0)
d = sp.diff
at = lambda e: sp.simplify(e.subs(z, z0))
kernels = {
    'mobility par (mu0 eps)': (6 * eta / 4 * at(Rtt + Rll), 1),
    'mobility perp (mu0 eps)': (6 * eta / 2 * at(Rzz), 1),
    'rotation par (mu0^r eps^3)': (eta / 2 * at(d(Rtt + Rll, z, z0) + I * q * d(Rlz, z)
                                              - I * q * d(Rzl, z0) + q**2 * Rzz), 3),
    'rotation perp (mu0^r eps^3)': (eta * at(q**2 * Rtt), 3),
    'coupling (eps^2/(8 pi eta R^2))': (eta * at(d(Rtt + Rll, z) - I * q * Rzl), 2),
}
print('reciprocity (velocity per torque = coupling):',
      sp.simplify(at(d(Rtt + Rll, z) - I * q * Rzl) - at(d(Rtt + Rll, z0) + I * q * Rlz)))
groups = moduli_in_groups(z0)
dens = (('D_l', b, b - 2 * I * x, 2 * I * x), ('D_t', bt, bt / 2 - I * x, 2 * I * x),
        ('D_b', B, B - I * x**3, I * x**3))
for name, (K, power) in kernels.items():
    e = (K * q).subs(groups).subs(q, x / z0) / z0          # q dq -> x dx
    e = sp.cancel(sp.together(sp.simplify(e * z0**power * sp.exp(2 * x))))
    rest, terms, wall = e, [], 0
    for dn, var, den, root in dens:
        if not e.has(var):
            continue
        c = sp.factor(sp.cancel(sp.cancel(e * den).subs(var, root)))
        rest -= c / den
        terms.append('i (%s)/%s' % (sp.factor(sp.expand(c / I)), dn))
        wall += sp.integrate(sp.cancel(c / den.subs(var, 0)) * sp.exp(-2 * x), (x, 0, sp.oo))
    print('%s: e^{-2x} [%s], remainder %s, hard wall %s'
          % (name, ' + '.join(terms), sp.simplify(rest), sp.nsimplify(wall)))

# The coupling's sign, by an independent route.  (1) This file's Fourier
# framework at a hard wall (the moduli to inf): the eps^2 term vanishes
# and the eps^4 term, Faxen's (R^2/6) lap_0 of the force's own field, is
# +eps^4/8 per 1/(8 pi eta R^2).  (2) Blake's real-space image system
# (J. R. Blake, Proc. Camb. Phil. Soc. 70, 303 (1971)), checked for no
# slip at the wall: Omega_y per F_x = (1/2) curl (1 + a^2/6 lap_0) G^R F
# at x0, and by reciprocity U_x per T_y = (1 + a^2/6 lap) of the rotlet
# (1/2) curl_x0 G^R T at x0.  All three give +(a/h)^4/8 with z from the
# wall to the particle, the sense of rolling on the wall, which is the
# sense lubrication gives near contact (tests/test_rotation.c ties it to
# Goldman, Cox & Brenner's exact wall, wall_exact.c).
Rc = sp.simplify(d(Rtt + Rll, z) - I * q * Rzl)
hard = Rc
for s_ in (a, a_s, ab3):
    hard = sp.limit(hard, s_, sp.oo)
Rs = sp.symbols('R', positive=True)
for name, e in (('eps^2', hard),
                ('eps^4', Rs**2 / 6 * (sp.diff(hard, z0, 2) - q**2 * hard))):
    v = sp.integrate(sp.simplify(eta * e.subs(z, z0) * q), (q, 0, sp.oo))
    print('coupling at a hard wall, Fourier, %s term per 1/(8 pi eta R^2):' % name,
          sp.simplify(v * Rs**2))
xb, yb, zb, xi, et, hb, ab = sp.symbols('x_b y_b z_b xi eta_b h_b a_b', real=True)
Xb = sp.Matrix([xb, yb, zb])
X0b = [xi, et, hb]


def stokeslet(r):
    n = sp.sqrt(r.dot(r))
    return sp.eye(3) / n + r * r.T / n**3


rb = Xb - sp.Matrix(X0b)
Rb = Xb - sp.Matrix([xi, et, -hb])
Rbn = sp.sqrt(Rb.dot(Rb))
Gb = stokeslet(rb) - stokeslet(Rb)
for i in range(3):
    phi = hb * Rb[i] / Rbn**3 - ((1 if i == 2 else 0) / Rbn + Rb[i] * Rb[2] / Rbn**3)
    for j in range(3):
        Gb[i, j] += 2 * hb * (1 if j < 2 else -1) * sp.diff(phi, Xb[j])
print('Blake: no slip at the wall:',
      all(sp.simplify(Gb[i, j].subs(zb, 0)) == 0 for i in range(3) for j in range(3)))
GRb = Gb - stokeslet(rb)                      # per 1/(8 pi eta)
lap0 = lambda f: sum(sp.diff(f, v, 2) for v in X0b)
lapx = lambda f: sum(sp.diff(f, v, 2) for v in (xb, yb, zb))
atb = {xb: xi, yb: et, zb: hb}
uF = GRb[:, 0] + ab**2 / 6 * GRb[:, 0].applyfunc(lap0)
om = sp.simplify((sp.diff(uF[0], zb) - sp.diff(uF[2], xb)).subs(atb) / 2)
uT = [sum(sp.LeviCivita(1, l, m) * sp.diff(GRb[i, m], X0b[l])
          for l in range(3) for m in range(3)) / 2 for i in range(3)]
ux = sp.simplify((uT[0] + ab**2 / 6 * lapx(uT[0])).subs(atb))
print('Blake: Omega_y per F_x, U_x per T_y, per 1/(8 pi eta a^2):',
      sp.simplify(om * ab**2), sp.simplify(ux * ab**2))

# Time domain (src/theory/rotation_td.h).  Each term above is
# -c int P e^{-2x} r/(r + i omega T) dx: its response function (e^{+i omega t})
# is (r/T) e^{-r t/T} for t > 0, whose MSD correction is t g(r t/T), and the
# x-integral of the shear terms (P = x^2, r = 2x or x) is J_2 in closed form.
t, s, w, r, T, A = sp.symbols('t s omega r T a', positive=True)
resp = r / T * sp.exp(-r * s / T)
print('transform of the response = r/(r + i omega T):',
      sp.simplify(sp.integrate(resp * sp.exp(-I * w * s), (s, 0, sp.oo),
                               conds='none') - r / (r + I * w * T)) == 0)
gfun = lambda y: 1 - (1 - sp.exp(-y)) / y
# MSD = 2 int_0^t (t - s) phi(s) ds, phi = D resp: its correction per 2 D
msd = sp.integrate((t - s) * resp, (s, 0, t))
print('MSD correction = t g(r t/T):', sp.simplify(msd - t * gfun(r * t / T)) == 0)
J2 = sp.integrate(x**2 * sp.exp(-2 * x) * gfun(A * x), (x, 0, sp.oo))
print('J_2(a) = a (a + 3)/(4 (2 + a)^2):',
      sp.simplify(J2 - A * (A + 3) / (4 * (2 + A)**2)) == 0)
