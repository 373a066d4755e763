#!/usr/bin/python3
"""Drag of a disc held in the SPH channel (fixed_discs: true; libsuspension/src/methods/sph/README.md "Fixed discs").

Usage: /usr/bin/python3 fixed_disc_drag.py RESULT.h5 [START_VISCOUS_TIMES] [MU0]

Reads the record /checkpoint/simulation/fixed_discs (block means of F_x every 100 steps), the
series v_av and the parameters, and prints, over the window t > START x tau (tau = L^2/(pi^2 nu),
default 3):
  F        mean drag per unit length (paper's units: mass length/time^2), with its standard error
           from the means of 8 equal sub-windows (their spread; the block means are correlated);
  drift    the second half's mean minus the first half's (a drift left in the window);
  U        the mean fluid velocity, v_av (mass-weighted over fluid and the resting disc) x M/M_f;
  lambda   F/(mu U): the drag coefficient against the channel's mean velocity, with mu = MU0 if
           given (the pure fluid's measured viscosity at the same N), else the model's nu rho0;
  lambda_c F/(mu U_c), U_c = 1.5 U (the centre-line velocity of the undisturbed parabola);
  Re       rho0 U (2R)/mu.
HDF5 is read with h5dump (h5text.py).
"""
import sys

import numpy as np

from h5text import attribute, dataset


def main():
    path = sys.argv[1]
    start = float(sys.argv[2]) if len(sys.argv) > 2 else 3.0
    sph = "/parameters/sph"
    nu = attribute(path, sph, "kinematic_viscosity")
    rho0 = attribute(path, sph, "fluid_density")
    mu_model = attribute(path, sph, "model_viscosity")
    mu = float(sys.argv[3]) if len(sys.argv) > 3 else mu_model
    length = attribute(path, sph, "length")
    radius = attribute(path, sph, "radius")
    disc_mass = attribute(path, sph, "disc_mass")
    mass = attribute(path, sph, "mass")
    fluid = attribute(path, sph, "fluid_particles_used")
    tau = length * length / (np.pi ** 2 * nu)
    g = "/checkpoint/simulation/fixed_discs"
    t, fx = dataset(path, g + "/time"), dataset(path, g + "/force_x")
    keep = t > start * tau
    f = fx[keep]
    parts = np.array_split(f, 8)
    means = np.array([p.mean() for p in parts])
    force, force_se = f.mean(), means.std(ddof=1) / np.sqrt(len(means))
    half = len(f) // 2
    drift = f[half:].mean() - f[:half].mean()
    ts, vav = dataset(path, "/series/time"), dataset(path, "/series/v_av")
    u = vav[ts > start * tau].mean() * (fluid * mass + disc_mass) / (fluid * mass)
    lam = force / (mu * u)
    print(f"{path}: L = {length:.4g}, R = {radius:.4g} (R/(L/2) = {2 * radius / length:.4f}), nu = {nu:.4g}, "
          f"tau = {tau:.4g}, window t > {start:g} tau = {start * tau:.4g} .. {t[-1]:.4g} ({keep.sum()} blocks)")
    print(f"  F = {force:.5g} +- {force_se:.2g} (mass length/time^2 per unit length); second half - first half "
          f"= {drift:+.3g}")
    print(f"  U = {u:.5g}; mu = {mu:.5g} (model {mu_model:.5g}); lambda = F/(mu U) = {lam:.4f} +- "
          f"{lam * force_se / force:.2g}; F/(mu U_c) = {lam / 1.5:.4f}; Re_D = {rho0 * u * 2 * radius / mu:.3f}")


if __name__ == "__main__":
    main()
