"""The seed's membrane-reflected Green's function (sympy), shared by
tools/exact_derivation.py, order4_derivation.py and rotation_derivation.py.

The steady Stokes flow of a point force at height h above a membrane at
z = 0, in 2D Fourier space (wavevector q along the longitudinal
direction l, t transverse), from the seed paper's equations: the
fourth-order equation for v_z with the sources F_z delta(z - h) and
F_l delta'(z - h), v_l = (i/q) v_z', the transverse equation for v_t,
and the membrane's jumps
  [v_t'] = -i alpha_s q^2 v_t,  [v_z''] = -4 i alpha q^2 v_z',
  [v_z'''] = 4 i alpha_b^3 q^6 v_z   (v, v_z' continuous),
with alpha = 2 h/beta, alpha_s = 4 h/beta_t, alpha_b = 2 h/beta_b
(moduli_in_groups(h)).  reflected_green(h) gives the field between the
membrane and the force (0 < z < h) less the same with no membrane.
"""
import os
import pickle

import sympy as sp

q, eta = sp.symbols('q eta', positive=True)
z = sp.symbols('z', real=True)
a, a_s, ab3, at = sp.symbols('alpha alpha_s alpha_b3 alpha_t')
x, b, bt, B = sp.symbols('x beta beta_t B', positive=True)
I = sp.I


def between(up, mid, lo, jumps_h, jumps_0, unknowns, h):
    """mid (0 < z < h) with the conditions at h and at 0 imposed."""
    eqs = [e.subs(z, h) for e in jumps_h(up, mid)]
    eqs += [e.subs(z, 0) for e in jumps_0(mid, lo)]
    return sp.simplify(mid.subs(sp.solve(eqs, unknowns, dict=True)[0]))


def v_z(Fz, Fl, h, tension=False):
    """v_z of the force (F_l, F_z) at height h, per 1 (eta: the viscosity);
    tension adds alpha_t q^4 to the normal jump's alpha_b3 q^6."""
    A = sp.symbols('A1:9')
    up = (A[0] + A[1] * z) * sp.exp(-q * z)
    mid = (A[2] + A[3] * z) * sp.exp(-q * z) + (A[4] + A[5] * z) * sp.exp(q * z)
    lo = (A[6] + A[7] * z) * sp.exp(q * z)
    d = lambda f, n: sp.diff(f, z, n)
    at_h = lambda u, m: [u - m, d(u - m, 1), d(u - m, 2) - I * q * Fl / eta,
                         d(u - m, 3) - q**2 * Fz / eta]
    at_0 = lambda m, l: [m - l, d(m - l, 1),
                         d(m - l, 2) + 4 * I * a * q**2 * d(m, 1),
                         d(m - l, 3) - 4 * I * (ab3 * q**6 + (at * q**4 if tension else 0)) * m]
    return between(up, mid, lo, at_h, at_0, A, h)


def v_t(h):
    """v_t of a unit transverse force at height h."""
    C = sp.symbols('C1:5')
    up = C[0] * sp.exp(-q * z)
    mid = C[1] * sp.exp(q * z) + C[2] * sp.exp(-q * z)
    lo = C[3] * sp.exp(q * z)
    d = lambda f: sp.diff(f, z)
    at_h = lambda u, m: [u - m, d(u - m) + 1 / eta]
    at_0 = lambda m, l: [m - l, d(m - l) + I * a_s * q**2 * m]
    return between(up, mid, lo, at_h, at_0, C, h)


def reflected(G):
    """G less the same with no membrane (every modulus 0)."""
    return sp.simplify(G - G.subs({a: 0, a_s: 0, ab3: 0, at: 0}))


def reflected_green(h, cache=None, tension=False):
    """The reflected components Rzz, Rzl, Rtt, Rlz, Rll (field index
    first) of a force at height h; cache names a file that keeps the
    three solved ones between runs (the solving takes the time);
    tension: with the tension term alpha_t (v_z)."""
    if cache and os.path.exists(cache):
        with open(cache, 'rb') as f:
            Rzz, Rzl, Rtt = pickle.load(f)
    else:
        Rzz, Rzl, Rtt = (reflected(v_z(1, 0, h, tension)),
                         reflected(v_z(0, 1, h, tension)),
                         reflected(v_t(h)))
        if cache:
            with open(cache, 'wb') as f:
                pickle.dump((Rzz, Rzl, Rtt), f)
    Rlz = I / q * sp.diff(Rzz, z)
    Rll = I / q * sp.diff(Rzl, z)
    return Rzz, Rzl, Rtt, Rlz, Rll


def moduli_in_groups(h):
    """alpha, alpha_s, alpha_b^3 in the groups beta, beta_t and
    B = beta_b^3/8 of a particle at height h."""
    return {a: 2 * h / b, a_s: 4 * h / bt, ab3: h**3 / B}
