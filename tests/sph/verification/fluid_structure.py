#!/usr/bin/python3
"""Structure of the SPH fluid: layered (the lattice's rows) or disordered (issue 16;
libsuspension/src/methods/sph/README.md "Disordered start").

Usage: /usr/bin/python3 fluid_structure.py [--every K] FILE [FILE ...]
  FILE.h5:   a result file: the final state (/checkpoint/simulation x, y, kind)
  FILE.h5md: H5MD snapshots: every K-th frame (default 1; /particles/all/position, species)

Per state, over the fluid particles (kind 0), with a0 = L / n, n = round(sqrt(N_fluid)):
  rows_wall, rows_bulk: the row order |<exp(2 pi i y / a0)>| over the particles within 5 a0 of
      a wall plane and over the rest. 1 on the lattice of rows y = (j + 1/2) a0, ~1/sqrt(count)
      without rows. It is what makes the pure channel's viscosity the layered 0.916 mu_model
      (README "The model viscosity": rows sliding past rows), and the shear along x leaves it
      intact, so it tells a layered flow from a disordered one; one sum per particle.
  psi4, psi6: the mean local bond-orientational order |(1/k) sum_k exp(i k theta_jk)| over the
      k = 4 (6) nearest neighbours, for particles more than 3 a0 from a wall: 1 for the square
      (hexagonal) lattice, ~0.3-0.45 in a liquid; psi6 catches a hexagonal re-crystallisation
      that the row order (period a0) would not.
  closest: the closest fluid pair (a0).
  With discs (H5MD with /particles/discs): psi4_near, psi6_near, count_near over the fluid
      particles within 5 a0 of a disc's outer ring (its radius: the members' largest distance
      from the centre), the neighbours from all fluid particles; the columns above then
      describe the whole fluid (the disc's neighbourhood is a few % of it).
Reads HDF5 with h5py (Debian's /usr/bin/python3).
"""
import sys

import h5py
import numpy as np


def local_order(x, y, length, a0, chosen):
    """psi4, psi6 (means over `chosen`) and the closest pair, by chunks of the distance matrix."""
    psi = {4: [], 6: []}
    closest = np.inf
    idx = np.nonzero(chosen)[0]
    for start in range(0, len(idx), 400):
        rows = idx[start:start + 400]
        dx = x[None, :] - x[rows, None]
        dx -= length * np.round(dx / length)
        dy = y[None, :] - y[rows, None]
        r2 = dx * dx + dy * dy
        r2[np.arange(len(rows)), rows] = np.inf
        closest = min(closest, np.sqrt(r2.min()))
        order = np.argsort(r2, axis=1)
        theta = np.arctan2(np.take_along_axis(dy, order[:, :6], 1), np.take_along_axis(dx, order[:, :6], 1))
        for k in (4, 6):
            psi[k].extend(np.abs(np.exp(1j * k * theta[:, :k]).mean(axis=1)))
    return np.mean(psi[4]), np.mean(psi[6]), closest / a0


def measures(x, y, length, discs=None):
    """discs: (centres [k][2], ring radius) or None."""
    n = int(round(np.sqrt(len(x))))
    a0 = length / n
    phase = np.exp(2j * np.pi * y / a0)
    wall = (y < 5 * a0) | (y > length - 5 * a0)
    psi4, psi6, closest = local_order(x, y, length, a0, (y > 3 * a0) & (y < length - 3 * a0))
    out = [abs(phase[wall].mean()), abs(phase[~wall].mean()), psi4, psi6, closest]
    if discs is not None:
        centres, ring = discs
        near = np.zeros(len(x), dtype=bool)
        for cx, cy in centres:
            dx = x - cx
            dx -= length * np.round(dx / length)
            near |= np.hypot(dx, y - cy) < ring + 5 * a0
        p4, p6, _ = local_order(x, y, length, a0, near)
        out += [p4, p6, int(near.sum())]
    return out


def main():
    args = sys.argv[1:]
    every = 1
    if args and args[0] == "--every":
        every, args = int(args[1]), args[2:]
    print("file frame step time rows_wall rows_bulk psi4 psi6 closest_a0 [psi4_near psi6_near count_near]")
    for path in args:
        with h5py.File(path, "r") as f:
            if "/checkpoint/simulation/x" in f:
                length = f["/parameters/sph"].attrs["length"]
                kind = f["/checkpoint/simulation/kind"][...]
                fluid = kind == 0
                x, y = f["/checkpoint/simulation/x"][...][fluid], f["/checkpoint/simulation/y"][...][fluid]
                x = np.mod(x, length)
                step = int(np.asarray(f["/series/step"])[-1]) if "/series/step" in f else -1
                time = float(np.asarray(f["/series/time"])[-1])
                print(path, "final", step, f"{time:.1f}", " ".join(f"{v:.4f}" for v in measures(x, y, length)))
                continue
            edges = np.asarray(f["/particles/all/box/edges"]).ravel()
            length = float(edges[0])
            pos = f["/particles/all/position/value"]
            species = f["/particles/all/species/value"]
            steps = f["/particles/all/position/step"][...]
            times = f["/particles/all/position/time"][...]
            has_discs = "/particles/discs/position/value" in f
            for k in range(0, pos.shape[0], every):
                fluid = species[k] == 0
                x, y = np.mod(pos[k][fluid, 0], length), pos[k][fluid, 1]
                discs = None
                if has_discs:
                    centres = np.asarray(f["/particles/discs/position/value"][k]).reshape(-1, 2)
                    mx, my = pos[k][species[k] == 2, 0], pos[k][species[k] == 2, 1]
                    ring = 0.0
                    for cx, cy in centres:
                        dx = mx - cx
                        dx -= length * np.round(dx / length)
                        r = np.hypot(dx, my - cy)
                        ring = max(ring, r[r < 0.25 * length].max())
                    discs = (np.column_stack([np.mod(centres[:, 0], length), centres[:, 1]]), ring)
                print(path, k, int(steps[k]), f"{times[k]:.1f}",
                      " ".join(f"{v:.4f}" for v in measures(x, y, length, discs)))
                sys.stdout.flush()


if __name__ == "__main__":
    main()
