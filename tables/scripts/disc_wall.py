#!/usr/bin/python3
"""Do the discs stick to the walls? Residence and lag of every disc from a run's snapshots (issue 12).

Reads runs made with `snapshots: {interval: N}` (RUN.h5 and its RUN.h5md; h5py and numpy, Debian
python3-h5py) and writes two CSV files:

  OUT-frames.csv   one row per disc and snapshot: run, t (model time), disc, y (model length),
                   gap (a: the centre's distance from the nearer wall plane, y = 0 or L, less R),
                   v_rel (the disc's x velocity over the interval to the next snapshot, from its
                   unwrapped displacement, less the run's time-averaged fluid profile vx at the disc's
                   mean y, over v_av: 1); only snapshots in the run's steady window
                   (t >= /result/steady_start_time).
  OUT-summary.csv  one row per run: run, discs, frames, mu_s (model mass/time) and its stderr,
                   accepted (steady_state_reliable and the window >= 20 tau_int), at_wall (the
                   fraction of disc-frames with gap < GAP_AT_WALL a), longest (the longest
                   uninterrupted stay of one disc at a wall, model time), v_rel_wall and v_rel_bulk
                   (mean v_rel of the disc-frames at a wall and away from it, 1), window_tau (the
                   steady window in tau_int of v_av), shear_weight (<w> of the steady frames,
                   libsuspension/src/run/README.md "Where the discs are"), c_eff and einstein_mu_r
                   (1 + 2 c_eff <w>: the 2D Einstein limit at these discs).

GAP_AT_WALL = 2 a: a disc's outer ring sits at R, the wall row at the plane, so gap < 2 a means the
ring is within the first fluid layers of the wall (the ring-wall distance at the minimum of eq. (6)
is ~1.1 a, tables/README.md "Session 10"). The profile is the run's own /profile/vx (bins across the
channel, averaged over the steady window), so v_rel measures how far a disc lags the fluid that
would be at its centre: a disc held at the wall lags by the local fluid speed.

Usage: disc_wall.py OUT RUN [RUN ...]     (RUN without the .h5 suffix; writes OUT-frames.csv and
OUT-summary.csv, each to a temporary name first, then renamed into place)
"""
import os
import sys

import h5py
import numpy as np

GAP_AT_WALL = 2.0  # a


def scalar(f, name):
    return float(f[name][()])


def analyse(run):
    with h5py.File(run + ".h5", "r") as f:
        length = float(f["/parameters/channel"].attrs["length"])
        particles = int(f["/parameters/channel"].attrs["fluid_particles"])
        start = scalar(f, "/result/steady_start_time")
        mu, mu_err = scalar(f, "/result/viscosity"), scalar(f, "/result/viscosity_stderr")
        v_av = scalar(f, "/result/v_av")
        steady = int(f["/result"].attrs["steady_state_reliable"])
        window = float(f["/series/time"][-1]) - start  # the steady window, model time
        tau = scalar(f, "/result/correlation_time")
        prof_y, prof_vx = f["/profile/y"][()], f["/profile/vx"][()]
        ring = float(f["/disc_density"].attrs["ring_radius"]) * length / np.sqrt(particles)
        c_eff = scalar(f, "/result/effective_concentration")
    with h5py.File(run + ".h5md", "r") as g:
        pos = g["/particles/discs/position/value"][()]
        times = g["/particles/discs/position/time"][()]
        radius = g["/particles/discs/radius"][()]
    a = length / np.sqrt(particles)
    y = pos[:, :, 1]
    gap = (np.minimum(y, length - y) - radius[None, :]) / a
    # x velocity over each interval, from the unwrapped displacement (periodic in x; a disc moves far
    # less than L/2 between snapshots)
    dx = np.diff(pos[:, :, 0], axis=0)
    dx -= length * np.round(dx / length)
    dt = np.diff(times)[:, None]
    vx = dx / dt
    y_mid = 0.5 * (y[1:] + y[:-1])
    v_fluid = np.interp(y_mid, prof_y, prof_vx)
    v_rel = (vx - v_fluid) / v_av
    keep = times[:-1] >= start
    rows = []
    for k in np.nonzero(keep)[0]:
        for d in range(y.shape[1]):
            rows.append(f"{os.path.basename(run)},{times[k]:.1f},{d},{y[k, d]:.4f},{gap[k, d]:.4f},{v_rel[k, d]:.5f}")
    g_steady, v_steady = gap[:-1][keep], v_rel[keep]
    wall = g_steady < GAP_AT_WALL
    longest = 0.0
    step = float(np.median(dt))
    for d in range(y.shape[1]):
        run_length = best = 0
        for w in wall[:, d]:
            run_length = run_length + 1 if w else 0
            best = max(best, run_length)
        longest = max(longest, best * step)
    # the shear weight <w> of the steady frames (libsuspension/src/run/README.md "Where the discs are")
    # with the ring radius of the run, and the 2D Einstein limit 1 + 2 c_eff <w>
    u = (y[:-1][keep] - 0.5 * length) / length
    shear_weight = float(np.mean(12.0 * (u * u + 0.25 * (ring / length) ** 2))) if u.size else np.nan
    accepted = steady == 1 and (window / tau >= 20.0 if np.isfinite(window) and tau > 0 else False)
    summary = (f"{os.path.basename(run)},{y.shape[1]},{int(keep.sum())},{mu:.5f},{mu_err:.5f},{int(accepted)},"
               f"{wall.mean() if wall.size else np.nan:.4f},{longest:.0f},"
               f"{v_steady[wall].mean() if wall.any() else np.nan:.4f},"
               f"{v_steady[~wall].mean() if (~wall).any() else np.nan:.4f},{window / tau if tau > 0 else np.nan:.1f},"
               f"{shear_weight:.4f},{c_eff:.4f},{1 + 2 * c_eff * shear_weight:.4f}")
    return rows, summary


def write(path, lines):
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(path + ".tmp", path)  # nothing half-written


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out, runs = sys.argv[1], sys.argv[2:]
    frames = ["# every disc at every steady snapshot; made by tables/scripts/disc_wall.py " + " ".join(runs),
              "run,t,disc,y,gap_a,v_rel"]
    summary = ["# per run: discs at the walls and their lag; made by tables/scripts/disc_wall.py (gap < "
               f"{GAP_AT_WALL} a = at a wall; v_rel in units of v_av; longest in model time)",
               "run,discs,frames,mu_s,mu_s_stderr,accepted,at_wall,longest,v_rel_wall,v_rel_bulk,window_tau,"
               "shear_weight,c_eff,einstein_mu_r"]
    for run in runs:
        rows, line = analyse(run)
        frames += rows
        summary.append(line)
    write(out + "-frames.csv", frames)
    write(out + "-summary.csv", summary)


if __name__ == "__main__":
    main()
