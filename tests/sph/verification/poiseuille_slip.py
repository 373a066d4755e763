#!/usr/bin/python3
"""Slip length and viscosity of a pure-fluid SPH channel run (issue 16; libsuspension/src/methods/sph/README.md).

Usage: /usr/bin/python3 poiseuille_slip.py RESULT.h5

The steady profile /profile/vx (the driver's average over the steady window) is fitted by a
parabola over the bins of the inner 90 % of the channel (as tests/sph/support/parabola_fit.hpp);
its zeros y0 < y1 give the slip lengths -y0/a and (y1 - L)/a beyond the wall planes y = 0 and L
(the no-slip plane of the boundary particles). Printed beside: mu_s by eq. (5) and from the
curvature (/result), both over the model viscosity nu rho0, and over the layered value
0.916 nu rho0 (README "The model viscosity"), the fit's rms residual over the peak.
"""
import sys

import numpy as np

from h5text import attribute, dataset, fit_parabola


def main():
    path = sys.argv[1]
    sph = "/parameters/sph"
    a = attribute(path, sph, "distance")
    length = attribute(path, sph, "length")
    mu_model = attribute(path, sph, "model_viscosity")
    y, vx = dataset(path, "/profile/y"), dataset(path, "/profile/vx")
    inner = (y > 0.05 * length) & (y < 0.95 * length)
    c0, c1, c2 = fit_parabola(y[inner], vx[inner])
    disc = np.sqrt(c1 * c1 - 4 * c2 * c0)
    zeros = sorted([(-c1 + disc) / (2 * c2), (-c1 - disc) / (2 * c2)])
    residual = vx[inner] - (c0 + c1 * y[inner] + c2 * y[inner] ** 2)
    mu = dataset(path, "/result/viscosity")[0]
    mu_se = dataset(path, "/result/viscosity_stderr")[0]
    mu_profile = dataset(path, "/result/viscosity_profile")[0]
    steady = dataset(path, "/result/steady_start_time")[0]
    t_end = dataset(path, "/series/time")[-1]
    print(f"{path}: a = {a:.4g}, L = {length:.4g}, steady window {steady:.4g} .. {t_end:.4g}")
    print(f"  slip lengths {-zeros[0] / a:+.3f} a (y = 0), {(zeros[1] - length) / a:+.3f} a (y = L); "
          f"rms residual {np.sqrt(np.mean(residual ** 2)) / vx.max():.2e} of the peak")
    print(f"  mu_s (eq. 5) = {mu:.5g} +- {mu_se:.2g}: {mu / mu_model:.4f} mu_model, {mu / (0.916 * mu_model):.4f} x "
          f"layered; mu_profile = {mu_profile:.5g} ({mu_profile / mu_model:.4f} mu_model); mu_model = {mu_model:.5g}")


if __name__ == "__main__":
    main()
