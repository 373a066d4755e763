#!/usr/bin/python3
"""The local viscosity across the channel against the local area fraction of the discs (issue 12).

    local_rheology.py OUT MU0 RUN.h5 [RUN.h5 ...]

Eq. (5) gives one viscosity per run, a flux average over a suspension that is not uniform across the
channel: the walls keep the disc centres a radius away (a depleted layer), and the discs gather in
bands (`/disc_density/centre_density`). This script measures, per run and per height y, the local
viscosity of the steady flow and the local area fraction of the discs, so that the eq. (5) table can
be set against a local law mu(phi):

  stress   tau(y) = rho_s g (y0 - y): the steady momentum balance of the channel with a uniform body
           force density; rho_s g = 12 mu_s v_av / L^2 is read back from the run's own eq. (5) result
           (so no parameter is re-derived), y0 is the vertex of a parabola fitted to the central 40 % of
           the profile (where the stress vanishes);
  rate     du/dy: a straight line fitted by weighted least squares to the fluid velocity profile
           (`/profile/vx`, `/profile/vx_stderr`) over a window of W bins (default 5: 2.9 model lengths
           at N = 1e4, i.e. one disc radius R = L/20 either side of the bin: the scale below which a
           local law is not defined for discs of that size);
  fraction phi(y): the disc centres' height density (`/disc_density/centre_density`, normalised to 1)
           times the number of discs, convolved with the chord 2 sqrt(R_h^2 - d^2) of a disc of the run's
           hydrodynamic radius R_h (`/result/hydrodynamic_radius`, in a), over the channel length L,
           averaged over the same window as the rate;
  mu_loc   tau / (du/dy) / MU0, MU0 the pure fluid's eq. (5) viscosity at the same N (the campaign's mu0).

Bins are used where |y - y0| > 0.12 L (the stress and the rate both vanish at y0: their ratio is noise
there) and where the window lies more than R + 2 bins from each wall (the wall layer of the fluid).
Only runs with discs and a centre density are used for phi (runs of binaries before 25541e2 have none:
skipped with a note). The error of mu_loc is that of the fitted slope (the profile's own bin errors, which
ignore the correlation between neighbouring bins: a lower bound) and of y0.

Writes OUT.csv (one row per run and bin: file, c, y/L, phi, mu_loc, its stderr) and, binned in phi
(width 0.05), the mean and the standard error of the mean over the rows in the bin (OUT-binned.csv);
OUT.gp and OUT.png (gnuplot) draw the rows, the binned means and 2D Einstein 1 + 2 phi.
Files go to a temporary name first, then are renamed into place. Needs h5py and numpy.
"""
import math
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

WINDOW = 5          # bins of the slope and phi window (odd)
CENTRE_CUT = 0.12   # |y - y0| / L below which tau/gamma is noise
PHI_BIN = 0.05


def scalar(group, key):
    return float(group[key][()]) if key in group else math.nan


def run_rows(path, mu0):
    with h5py.File(path, "r") as f:
        r = f["result"]
        mu, v_av = scalar(r, "viscosity"), scalar(r, "v_av")
        c = scalar(r, "concentration")
        ch = f["parameters/channel"].attrs
        n, discs, length = int(ch["fluid_particles"]), int(ch["discs"]), float(ch["length"])
        y = f["profile/y"][:]
        vx = f["profile/vx"][:]
        se = f["profile/vx_stderr"][:]
        if "disc_density/centre_density" not in f or not (c > 0):
            return [], "no disc centre density (pure fluid, or a binary before 25541e2)"
        yc = f["disc_density/centre_y"][:]
        nc = f["disc_density/centre_density"][:]
        rh_a = scalar(r, "hydrodynamic_radius")
    dy = y[1] - y[0]
    a = length / math.sqrt(n)          # the lattice spacing: L = sqrt(N) a
    radius = length / 20.0             # R = L/20 (eq. 8 keeps it at every N)
    rh = rh_a * a
    if not (mu > 0 and v_av > 0 and rh > 0):
        return [], "no steady eq. (5) result or no hydrodynamic radius"
    rho_g = 12.0 * mu * v_av / length ** 2
    central = (y > 0.3 * length) & (y < 0.7 * length)
    p = np.polyfit(y[central], vx[central], 2)
    y0 = -p[1] / (2.0 * p[0])
    # phi(y): centres' density (normalised to 1 over the bins) x discs x chord / L
    dyc = yc[1] - yc[0]
    weight = nc * dyc / max(np.sum(nc * dyc), 1e-300)
    d = np.abs(y[:, None] - yc[None, :])
    chord = np.where(d < rh, 2.0 * np.sqrt(np.maximum(rh * rh - d * d, 0.0)), 0.0)
    phi = discs * chord @ weight / length
    rows = []
    h = WINDOW // 2
    for i in range(h, len(y) - h):
        if abs(y[i] - y0) < CENTRE_CUT * length:
            continue
        if y[i] - h * dy < radius + 2 * dy or y[i] + h * dy > length - radius - 2 * dy:
            continue
        sl = slice(i - h, i + h + 1)
        w = 1.0 / np.maximum(se[sl], 1e-12) ** 2
        x = y[sl] - np.average(y[sl], weights=w)
        slope = np.sum(w * x * vx[sl]) / np.sum(w * x * x)
        slope_se = 1.0 / math.sqrt(np.sum(w * x * x))
        tau = rho_g * (y0 - y[i])
        mu_loc = tau / slope / mu0
        err = abs(mu_loc) * math.hypot(slope_se / slope, 0.5 * dy / abs(y0 - y[i]))
        rows.append((os.path.basename(path), c, y[i] / length, float(np.mean(phi[sl])), mu_loc, err))
    return rows, ""


def write_atomically(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as out:
        out.write(text)
    os.replace(tmp, path)


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    out, mu0, files = sys.argv[1], float(sys.argv[2]), sys.argv[3:]
    rows = []
    for path in files:
        got, note = run_rows(path, mu0)
        if note:
            print(f"local_rheology.py: {path}: skipped ({note})", file=sys.stderr)
        rows += got
    if not rows:
        sys.exit("local_rheology.py: no usable rows")
    head = (f"# local viscosity mu_loc = tau/(du/dy)/mu0 (mu0 = {mu0} model mass/time) against the local area\n"
            f"# fraction phi of the discs (R_h), window {WINDOW} bins; local_rheology.py\n")
    text = head + "file,c,y_over_L,phi,mu_loc,mu_loc_stderr\n"
    text += "".join(f"{f},{c:.3f},{yl:.4f},{ph:.4f},{m:.4f},{e:.4f}\n" for f, c, yl, ph, m, e in rows)
    write_atomically(out + ".csv", text)
    phis = np.array([r[3] for r in rows])
    mus = np.array([r[4] for r in rows])
    binned = head + "phi_lo,phi_hi,rows,runs,phi_mean,mu_loc_mean,mu_loc_stderr\n"
    for lo in np.arange(0.0, max(phis) + PHI_BIN, PHI_BIN):
        m = (phis >= lo) & (phis < lo + PHI_BIN)
        if m.sum() < 2:
            continue
        runs = len({rows[k][0] for k in np.nonzero(m)[0]})
        # rows of one run overlap (window 5): count each run's rows as one degree of freedom at most
        # per window, i.e. the error of the mean from the scatter over rows / sqrt(rows / WINDOW)
        dof = max(1.0, m.sum() / WINDOW)
        binned += (f"{lo:.2f},{lo + PHI_BIN:.2f},{m.sum()},{runs},{phis[m].mean():.4f},{mus[m].mean():.4f},"
                   f"{mus[m].std(ddof=1) / math.sqrt(dof):.4f}\n")
    write_atomically(out + "-binned.csv", binned)
    base = os.path.basename(out)
    gp = f"""set terminal pngcairo size 900,600
set output '{base}.png'
set datafile separator ','
set xlabel 'local area fraction {{/Symbol f}}(y) of the discs (R_h)'
set ylabel '{{/Symbol m}}_{{loc}}/{{/Symbol m}}_0 = {{/Symbol t}}/(du/dy)/{{/Symbol m}}_0'
set key left top
set grid
plot '{base}.csv' skip 3 using 4:5 with points pt 7 ps 0.4 lc rgb '#9999cc' title 'per run and height', \\
     '{base}-binned.csv' skip 3 using 5:6:7 with yerrorbars pt 5 ps 1.2 lc rgb '#cc0000' title 'mean per {{/Symbol f}} bin', \\
     1 + 2*x with lines lc rgb '#333333' dt 2 title '2D Einstein 1 + 2{{/Symbol f}}'
"""
    write_atomically(out + ".gp", gp)
    if shutil.which("gnuplot"):
        subprocess.run(["gnuplot", base + ".gp"], cwd=os.path.dirname(os.path.abspath(out)), check=True)
    print(binned, end="")


if __name__ == "__main__":
    main()
