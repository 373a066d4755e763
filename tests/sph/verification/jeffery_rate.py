#!/usr/bin/python3
"""Jeffery's rate of one free disc in the SPH channel (issue 16; libsuspension/src/methods/sph/README.md).

Usage: /usr/bin/python3 jeffery_rate.py RESULT.h5 SNAPSHOTS.h5md

omega: the slope of the disc's angle (/particles/discs/angle of the H5MD snapshots; the angle
is integrated without wrapping) over the frames of the steady window (t >= /result/
steady_start_time); y_c: the disc's mean height there. The shear rate u'(y_c) comes from the
parabola fitted to the steady profile (/profile/vx, the same window) over the inner 90 %.
Jeffery's rate for a circular disc in 2D is omega = -u'/2 (half the vorticity); in Poiseuille
flow the vorticity is linear in y, so the Faxen correction (its Laplacian) vanishes.
"""
import sys

import numpy as np

from h5text import attribute, dataset, fit_parabola


def main():
    result, frames = sys.argv[1], sys.argv[2]
    sph = "/parameters/sph"
    length = attribute(result, sph, "length")
    radius = attribute(result, sph, "radius")
    nu = attribute(result, sph, "kinematic_viscosity")
    t = dataset(frames, "/particles/discs/angle/time")
    angle = dataset(frames, "/particles/discs/angle/value")
    position = dataset(frames, "/particles/discs/position/value").reshape(len(t), -1, 2)
    steady = dataset(result, "/result/steady_start_time")[0]
    keep = t >= steady
    omega, _ = np.polyfit(t[keep], angle[keep], 1)
    yc = position[keep, 0, 1].mean()
    y, vx = dataset(result, "/profile/y"), dataset(result, "/profile/vx")
    inner = (y > 0.05 * length) & (y < 0.95 * length)
    c0, c1, c2 = fit_parabola(y[inner], vx[inner])
    shear = c1 + 2 * c2 * yc
    # The disc migrates across the channel (inertial migration), so the rate is also compared per
    # quarter of the window with the shear rate at that quarter's mean height: the quarters' ratios,
    # their mean and spread (the error of the mean ratio).
    tt, aa, yy = t[keep], angle[keep], position[keep, 0, 1]
    parts = np.array_split(np.arange(keep.sum()), 4)
    ratios = []
    for q in parts:
        rate = np.polyfit(tt[q], aa[q], 1)[0]
        ratios.append(rate / (-0.5 * (c1 + 2 * c2 * yy[q].mean())))
    ratios = np.array(ratios)
    # The flow itself still relaxes slowly (v_av drifts over the window), so also per quarter with the
    # shear rate of the no-slip parabola of that quarter's own mean velocity: u'(y) = 6 U (L - 2 y) / L^2
    # (U: v_av of the series over the quarter; the parabola's zeros are at the walls, slip < 0.01 a).
    ts, vav = dataset(result, "/series/time"), dataset(result, "/series/v_av")
    local = []
    for q in parts:
        u_mean = vav[(ts >= tt[q][0]) & (ts <= tt[q][-1])].mean()
        rate = np.polyfit(tt[q], aa[q], 1)[0]
        local.append(rate / (-3.0 * u_mean * (length - 2 * yy[q].mean()) / length ** 2))
    local = np.array(local)
    print(f"{result}: {keep.sum()} frames in the steady window t >= {steady:.4g}; disc at y = {yc / length:.4f} L "
          f"(range {yy.min() / length:.4f} .. {yy.max() / length:.4f})")
    print(f"  whole window: omega = {omega:.5e}, -u'(y_c)/2 = {-0.5 * shear:.5e}, ratio {omega / (-0.5 * shear):.4f}; "
          f"quarters' ratios {', '.join(f'{r:.4f}' for r in ratios)}: mean {ratios.mean():.4f} +- "
          f"{ratios.std(ddof=1) / np.sqrt(len(ratios)):.4f}; with each quarter's own v_av: "
          f"{', '.join(f'{r:.4f}' for r in local)}: mean {local.mean():.4f} +- {local.std(ddof=1) / np.sqrt(len(local)):.4f}; disc Re = |u'| R^2 / nu = {abs(shear) * radius ** 2 / nu:.3f}")

if __name__ == "__main__":
    main()
