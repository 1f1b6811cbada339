#!/usr/bin/env python3
"""scripts/bench_scipy.py DATA: SciPy's curve_fit on the data of bench's
fit_psd_3free line, for comparison in the same run (scripts/bench).

DATA holds mobsh's `psd perp` of the default set at f = 10, 20, ..
100000 Hz (columns f psd ...).  The model is the same as mobsh's: the
steady perpendicular mobility with exact bending, mu/mu0 = 1 + (R/z0)
(shear + bending), the shear and bending integrals of DESIGN.md section 3
in closed form (partial fractions: e^z E1(z) at the poles), and
S = 2 kT mu0 u / ((K mu0 u)^2 + (omega + K mu0 v)^2), u + i v = mu/mu0.
Free ks, kb, K (ka = C ks, C = 100) fitted in log from a start 30 % off,
sigma = psd/10 (blocks of n = 100 at the truth), as bench does.  Prints
the line `scipy_curve_fit_psd_3free points ns_per_point maxrelerr`, the
time in this process's CPU time (time.process_time), and a comment with
the model's largest relative distance from mobsh's psd at the truth (the
check that it is the same model)."""
import sys
import time

import numpy as np
from scipy.optimize import curve_fit
from scipy.special import exp1

KB = 1.380649e-23
R, Z0, ETA, T, C = 100e-9, 153e-9, 1.2e-3, 300.0, 100.0
TRUTH = np.array([5e-6, 2e-19, 1e-5])  # ks, kb, K


def eE1(z):
    """e^z E1(z), principal branch."""
    return np.exp(z) * exp1(z)


def shear_perp(beta):
    """(3/2) int i x^3 e^-2x/(beta - 2 i x) dx = -(3/4) int x^3 e^-2x/(x + a),
    a = i beta/2."""
    a = 0.5j * beta
    return -0.75 * (0.25 - a / 4 + a * a / 2 - a ** 3 * eE1(2 * a))


def bending_perp(beta_b):
    """(3/4) int i x^3 (1+x)^2 e^-2x/(c - i x^3) dx, c = beta_b^3/8:
    x^3 (1+x)^2 = (x^3 + d)(1+x)^2 - d (1+x)^2, d = i c, and
    1/(x^3 + d) = sum_r 1/(3 r^2 (x - r)) over the cube roots r of -d."""
    d = 1j * beta_b ** 3 / 8
    total = 0
    for k in range(3):
        r = (beta_b / 2) * np.exp(1j * (-np.pi / 6 + 2 * np.pi * k / 3))
        # int (1+x)^2 e^-2x/(x - r) = int (x + r + 2) e^-2x + (1+r)^2 G(r)
        g = eE1(-2 * r)  # int e^-2x/(x - r) dx, r off the positive axis
        total = total + (0.25 + (r + 2) / 2 + (1 + r) ** 2 * g) / (3 * r * r)
    return -0.75 * (1.25 - d * total)


def psd(f, ks, kb, K):
    omega = 2 * np.pi * f
    beta = 12 * Z0 * ETA * omega / (ks * (1 + C))
    beta_b = 2 * Z0 * np.cbrt(4 * ETA * omega / kb)
    m = 1 + (R / Z0) * (shear_perp(beta) + bending_perp(beta_b))
    mu0 = 1 / (6 * np.pi * ETA * R)
    u, v = m.real, m.imag
    return 2 * KB * T * mu0 * u / ((K * mu0 * u) ** 2 + (omega + K * mu0 * v) ** 2)


def main():
    data = np.loadtxt(sys.argv[1], comments="#")
    f, y = data[:, 0], data[:, 1]
    same = np.max(np.abs(psd(f, *TRUTH) / y - 1))

    def model(f, lks, lkb, lK):
        return psd(f, np.exp(lks), np.exp(lkb), np.exp(lK))

    start = np.log(TRUTH * np.array([1.3, 0.7, 1.3]))
    t0 = time.process_time()
    p, _ = curve_fit(model, f, y, p0=start, sigma=y / 10,
                     absolute_sigma=True, xtol=1e-12, ftol=1e-12)
    t1 = time.process_time()
    err = np.max(np.abs(np.exp(p) / TRUTH - 1))
    print("scipy_curve_fit_psd_3free\t%d\t%.6g\t%.3g" %
          (len(f), 1e9 * (t1 - t0) / len(f), err))
    print("# scipy model vs mobsh psd at the truth: largest relative "
          "difference %.3g (the same model)" % same)


if __name__ == "__main__":
    main()
