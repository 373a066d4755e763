#!/usr/bin/python3
"""Independent reference for the fixed-disc drag: 2D Stokes flow past a circular cylinder held at
the centre of a channel, periodic along the flow with period L (one cylinder per period, as the
SPH channel), walls at y = +-H, driven by a uniform body force G (issue 16; libsuspension/src/methods/sph/README.md
"Fixed discs"). Not SPH: the method of fundamental solutions with periodic Stokeslets.

  u = u_P + sum_k S(x - x_k) f_k / (4 pi mu),   u_P = G (H^2 - y^2) / (2 mu)  (Poiseuille)

S is the Stokeslet of a row of point forces of period L (Pozrikidis 1992, "Boundary integral and
singularity methods", sec. 7.2; checked below against a direct image sum):
  S_xx = -A - y A_y + 1,  S_xy = y A_x,  S_yy = -A + y A_y,  A = ln(2 cosh(k y) - 2 cos(k x)) / 2,
k = 2 pi / L. The strengths f_k sit on a circle inside the cylinder and on rows outside the walls;
they are fitted (least squares) so that u = 0 on the cylinder and the walls. The cylinder's drag is
minus the sum of the strengths inside it minus G pi r0^2 (below); U = flux / (2 H). Prints lambda = F/(mu U) against the
radius ratio k = r0/H, for the resolutions (M, P) given, so that convergence shows.

Usage: /usr/bin/python3 stokes_cylinder_channel.py [k ...]
"""
import sys

import numpy as np


def periodic_stokeslet(dx, dy, period):
    k = 2 * np.pi / period
    q = np.cosh(k * dy) - np.cos(k * dx)
    a = 0.5 * np.log(2 * q)
    a_x = 0.5 * k * np.sin(k * dx) / q
    a_y = 0.5 * k * np.sinh(k * dy) / q
    return -a - dy * a_y + 1, dy * a_x, -a + dy * a_y


def image_sum_stokeslet(dx, dy, period, images=20000):
    """The same by summing free-space Stokeslets -ln r I + x x / r^2 over images (asymptotic
    constants subtracted: the sums converge symmetric in n), for the check only."""
    n = np.arange(-images, images + 1)
    x = dx - n * period
    r2 = x * x + dy * dy
    far = n != 0
    sxx = -0.5 * np.log(r2) + x * x / r2
    syy = -0.5 * np.log(r2) + dy * dy / r2
    sxy = x * dy / r2
    cst = np.zeros_like(sxx)
    cst[far] = -np.log(np.abs(n[far] * period)) + 1.0
    csy = np.zeros_like(sxx)
    csy[far] = -np.log(np.abs(n[far] * period))
    return (sxx - cst).sum(), sxy.sum(), (syy - csy).sum()


def drag_coefficient(k_ratio, m=96, p=160, source_radius=0.6, wall_offset=None, half_width=1.0, period=2.0):
    mu, g = 1.0, 1.0
    r0 = k_ratio * half_width
    wall_offset = wall_offset if wall_offset is not None else 1.5 * period / p
    th = 2 * np.pi * np.arange(m) / m
    sources = [np.c_[source_radius * r0 * np.cos(th), source_radius * r0 * np.sin(th)]]
    xs = period * (np.arange(p) + 0.5) / p
    for side in (-1, 1):
        sources.append(np.c_[xs, side * (half_width + wall_offset) * np.ones(p)])
    sources = np.vstack(sources)
    thc = 2 * np.pi * (np.arange(2 * m) + 0.25) / (2 * m)
    points = [np.c_[r0 * np.cos(thc), r0 * np.sin(thc)]]
    xc = period * (np.arange(2 * p) + 0.25) / (2 * p)
    for side in (-1, 1):
        points.append(np.c_[xc, side * half_width * np.ones(2 * p)])
    points = np.vstack(points)
    dx = points[:, None, 0] - sources[None, :, 0]
    dy = points[:, None, 1] - sources[None, :, 1]
    sxx, sxy, syy = periodic_stokeslet(dx, dy, period)
    n_pts, n_src = len(points), len(sources)
    a = np.zeros((2 * n_pts, 2 * n_src))
    a[0::2, 0::2], a[0::2, 1::2] = sxx, sxy
    a[1::2, 0::2], a[1::2, 1::2] = sxy, syy
    a /= 4 * np.pi * mu
    u_p = g * (half_width ** 2 - points[:, 1] ** 2) / (2 * mu)
    rhs = np.zeros(2 * n_pts)
    rhs[0::2] = -u_p
    f, *_ = np.linalg.lstsq(a, rhs, rcond=None)
    residual = np.abs(a @ f - rhs).max() / u_p.max()
    # The force of the fluid on the cylinder: minus the singularities inside it, minus G pi r0^2 (the
    # traction of the Poiseuille part, whose viscous stress has divergence -G inside the cylinder too).
    # This is the body-force-driven drag (the SPH channel's: the disc's recorded pair force); in a
    # pressure-driven channel the pressure gradient adds G pi r0^2 (the "buoyancy" of the gradient).
    drag = -f[0:2 * m:2].sum() - g * np.pi * r0 ** 2
    # flux through x = period / 2 (midway between cylinders), Gauss-Legendre in y
    yq, wq = np.polynomial.legendre.leggauss(200)
    yq, wq = yq * half_width, wq * half_width
    dxq = period / 2 - sources[:, 0]
    dyq = yq[:, None] - sources[None, :, 1]
    qxx, qxy, _ = periodic_stokeslet(np.broadcast_to(dxq, dyq.shape), dyq, period)
    u = g * (half_width ** 2 - yq ** 2) / (2 * mu) + (qxx @ f[0::2] + qxy @ f[1::2]) / (4 * np.pi * mu)
    mean_u = (wq * u).sum() / (2 * half_width)
    # the force balance of one period: body force on the fluid = wall friction + drag
    # the force balance of one period: all singularities together carry the body force on the fluid
    # Check: the walls' friction, from du/dy at the walls, plus the drag carry the body force.
    xw = period * (np.arange(400) + 0.5) / 400
    eps = 1e-5

    def u_at(x, y):
        dxw, dyw = x[:, None] - sources[None, :, 0], y[:, None] - sources[None, :, 1]
        wxx, wxy, _ = periodic_stokeslet(dxw, dyw, period)
        return g * (half_width ** 2 - y ** 2) / (2 * mu) + (wxx @ f[0::2] + wxy @ f[1::2]) / (4 * np.pi * mu)

    one = np.ones_like(xw)
    lower = mu * (u_at(xw, (-half_width + eps) * one) - u_at(xw, -half_width * one)) / eps
    upper = mu * (u_at(xw, (half_width - eps) * one) - u_at(xw, half_width * one)) / eps
    walls = (lower.mean() + upper.mean()) * period
    body = g * (2 * half_width * period - np.pi * r0 ** 2)
    balance = (walls + drag) / body - 1
    return drag / (mu * mean_u), residual, drag, body, balance


def main():
    # Check the periodic Stokeslet against the image sum at a few points.
    for dx, dy in [(0.3, 0.2), (0.9, -0.7), (0.05, 1.3)]:
        closed = periodic_stokeslet(np.array(dx), np.array(dy), 2.0)
        summed = image_sum_stokeslet(dx, dy, 2.0)
        diff = [float(c) - s for c, s in zip(closed, summed)]
        print(f"periodic Stokeslet at ({dx}, {dy}): closed form - image sum: xx {diff[0]:+.6f}, xy {diff[1]:+.1e}, "
              f"yy {diff[2]:+.6f} (a constant times I is a uniform flow: it cannot change the fitted solution)")
    ks = [float(v) for v in sys.argv[1:]] or [0.1, 0.11, 0.12, 0.2]
    for k in ks:
        for m, p in [(48, 100), (96, 160), (128, 240)]:
            lam, res, drag, body, balance = drag_coefficient(k, m, p)
            print(f"k = r0/H = {k:.4f}, M = {m}, P = {p}: body-force driven lambda = F/(mu U) = {lam:.5f} "
                  f"(F/(mu U_c) = {lam / 1.5:.5f}; pressure-driven: {(drag + np.pi * k * k) / drag * lam:.5f}, "
                  f"U_c: {(drag + np.pi * k * k) / drag * lam / 1.5:.5f}), drag share of the body force {drag / body:.4f}; "
                  f"max boundary residual {res:.1e} of the peak, (walls + drag)/body - 1 = {balance:+.1e}")


if __name__ == "__main__":
    main()
