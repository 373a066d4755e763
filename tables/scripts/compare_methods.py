#!/usr/bin/python3
"""PD against SPH on one table and one plot (issue 16): mu_r(c) of several campaign files side by side.

    compare_methods.py OUT REFERENCE SET [SET ...]

Each SET (and REFERENCE) is LABEL=FILE.h5:METHOD, a campaign file (`suspension campaign`'s NAME.h5)
and the method whose table to take (/methods/METHOD/table). Writes
  OUT.csv   one row per c and set: c, set, runs, accepted, mu_r, mu_r_stderr, and against REFERENCE
            (same c): the difference, its combined standard error sqrt(se^2 + se_ref^2) and z (their
            ratio), the marker below, and c_eff (nan for files from before it was measured); a set from before the acceptance rules (no `accepted` column) counts every run;
  OUT.gp    the gnuplot script that draws OUT.png from OUT.csv (run here when gnuplot is installed).
mu_r_stderr is the campaign table's (the error of the mean over the accepted placements, mu0's error
propagated); a row with fewer than 2 accepted runs has no placement spread and its stderr is the one
run's own error, which understates the placement scatter: such rows are marked (accepted < 2) and
left out of the agreement count. Each set's dilute limit (the CSV's last lines): mu_r - 1 = k x + b x^2
fitted over its rows with x = c_eff <= 0.25, against the 2D Einstein coefficient of a rigid disc, 2, times the
shear weight <w> of discs spread evenly (eq. (5) weighs a disc by its height; the walls keep the centres out of the
strips where that weight is largest): k = 2 <w> = 1.57.
Files are written to a temporary name and renamed into place. Needs h5py and numpy.
"""
import math
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

DILUTE_MAX = 0.25  # the rows of the dilute-limit fit: c_eff <= 0.25
# <w> of disc centres spread evenly over [R_r + a, L - R_r - a] at N = 1e4 (R_r = L/20, a = L/100):
# 4 (0.441)^2 + 3 (0.049)^2 (libsuspension/src/run/README.md "Where the discs are"); 0.75 at N = 2500
EVEN_WEIGHT = 0.785


def load(spec):
    label, rest = spec.rsplit("=", 1)  # the label may hold "=" (N = 1e4), the path not
    if any(ch in label for ch in ",'_"):
        sys.exit(f"compare_methods.py: label '{label}': no ',' (a CSV field), no quote and no '_' (gnuplot text)")
    path, method = rest.rsplit(":", 1)
    with h5py.File(path, "r") as f:
        t = f[f"/methods/{method}/table"]
        c = t["c"][()]
        n = len(c)
        accepted = t["accepted"][()] if "accepted" in t else t["count"][()]
        finished = t["finished"][()] if "finished" in t else t["count"][()]
        rows = {round(float(c[i]), 3): dict(runs=int(finished[i]), accepted=int(accepted[i]),
                                            mu_r=float(t["mu_r"][i]), se=float(t["mu_r_stderr"][i]),
                                            c_eff=float(t["c_eff"][i]) if "c_eff" in t else math.nan)
                for i in range(n)}
        rules = "acceptance" if "accepted" in t else "no acceptance (older rules)"
    return label, rows, rules, path


def dilute_limit(rows, c_max=DILUTE_MAX):
    """Weighted least squares of mu_r - 1 = k x + b x^2 over the rows with 0 < x <= c_max, x the
    row's c_eff (its nominal c where c_eff was not measured); weights 1/stderr^2. Returns (k, se_k,
    b, se_b, chi2/dof, n, axis); the standard errors are the parametric ones, scaled by
    sqrt(chi2/dof) when that exceeds 1 (the rows scatter more than their errors)."""
    pts = []
    axis = "c_eff"
    for c, r in rows.items():
        x = r["c_eff"] if math.isfinite(r["c_eff"]) else c
        if not math.isfinite(r["c_eff"]):
            axis = "c (nominal)"
        if 0 < x <= c_max and r["accepted"] >= 1 and r["se"] > 0 and math.isfinite(r["mu_r"]):
            pts.append((x, r["mu_r"] - 1.0, r["se"]))
    if len(pts) < 3:
        return None
    x = np.array([p[0] for p in pts]); y = np.array([p[1] for p in pts]); w = 1 / np.array([p[2] for p in pts]) ** 2
    a = np.stack([x, x * x], axis=1)
    cov = np.linalg.inv(a.T @ (a * w[:, None]))
    beta = cov @ (a.T @ (w * y))
    chi2 = float(np.sum(w * (y - a @ beta) ** 2)) / (len(pts) - 2)
    scale = math.sqrt(max(1.0, chi2))
    return beta[0], math.sqrt(cov[0, 0]) * scale, beta[1], math.sqrt(cov[1, 1]) * scale, chi2, len(pts), axis


def write(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)  # nothing half-written


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    out = sys.argv[1]
    sets = [load(s) for s in sys.argv[2:]]
    ref_label, ref, _, _ = sets[0]
    lines = ["# mu_r = mu_s/mu0 per c of several campaigns; made by tables/scripts/compare_methods.py " +
             " ".join(sys.argv[2:]),
             "# " + "; ".join(f"{lab}: {path} ({rules})" for lab, _, rules, path in sets),
             f"# diff, diff_stderr, z: against {ref_label} at the same c (combined standard error); "
             "marked = 1 where either side has fewer than 2 accepted runs",
             "c,set,runs,accepted,mu_r,mu_r_stderr,diff,diff_stderr,z,marked,c_eff"]
    agree = {}
    for label, rows, _, _ in sets:
        for c in sorted(rows):
            r = rows[c]
            d = ds = z = math.nan
            marked = int(r["accepted"] < 2)
            if label != ref_label and c in ref and c > 0:
                d = r["mu_r"] - ref[c]["mu_r"]
                ds = math.hypot(r["se"], ref[c]["se"])
                z = d / ds if ds > 0 else math.nan
                marked = int(r["accepted"] < 2 or ref[c]["accepted"] < 2)
                if not marked and c <= 0.4 and math.isfinite(z):
                    agree.setdefault(label, []).append((c, abs(z) <= 2.0))
            lines.append(f"{c:g},{label},{r['runs']},{r['accepted']},{r['mu_r']:.5g},{r['se']:.4g},"
                         f"{d:.4g},{ds:.4g},{z:.3g},{marked},{r['c_eff']:.4g}")
    for label, results in agree.items():
        ok = [c for c, good in results if good]
        lines.append(f"# {label} against {ref_label}, c <= 0.4 with >= 2 accepted runs each: |z| <= 2 at "
                     f"{len(ok)} of {len(results)} c ({', '.join(f'{c:g}' for c in ok)})")
    for label, rows, _, _ in sets:
        fit = dilute_limit(rows)
        if fit is None:
            lines.append(f"# {label}: dilute limit not fitted (fewer than 3 rows with c_eff <= {DILUTE_MAX})")
            continue
        k, sk, b, sb, chi2, n, axis = fit
        lines.append(f"# {label}: dilute limit mu_r - 1 = k x + b x^2 over {n} rows with 0 < x = {axis} <= {DILUTE_MAX}: "
                     f"k = {k:.3g} +- {sk:.2g} (2D Einstein, discs spread evenly over the strip their centres can reach: "
                     f"2 <w> = {2 * EVEN_WEIGHT:.3g}, z = {(k - 2 * EVEN_WEIGHT) / sk:.2g}), b = {b:.3g} +- {sb:.2g}, "
                     f"chi2/dof = {chi2:.3g}")
    write(out + ".csv", "\n".join(lines) + "\n")
    png = out + ".png"
    plots = []
    for k, (label, _, _, _) in enumerate(sets):
        shift = 0.004 * (k - (len(sets) - 1) / 2)  # spread the error bars a little along c
        plots.append(f"csv using ($1+{shift}):(sel('{label}', 5)):(sel('{label}', 6)) with yerrorlines "
                     f"pt {5 + 2 * k} lw 1.5 title '{label}'")
    gp = "\n".join([
        f"# {png} from {out}.csv (tables/scripts/compare_methods.py):  gnuplot {out}.gp",
        "set terminal pngcairo size 900,650 enhanced font 'DejaVu Sans,11'",
        f"set output '{png}'",
        f"csv = '{out}.csv'",
        "set datafile separator ','",
        "set title '{/Symbol m}_r(c) of each set (label: method, law, N), error bars: standard error of the mean over placements'",
        "set xlabel 'c (nominal area fraction, {/Symbol p}R^2 N_p / L^2)'",
        "set ylabel '{/Symbol m}_s / {/Symbol m}_0'",
        "set logscale y", "set key top left", "set grid", "set xrange [-0.02:0.62]", "set yrange [0.8:150]",
        "sel(name, col) = (strcol(2) eq name) ? column(col) : 1/0",
        "einstein(x) = x <= 0.25 ? 1 + 2 * x : 1/0  # the 2D dilute limit of a disc, [mu] = 2",
        "plot " + ", \\\n     ".join(plots + ["einstein(x) with lines dt 2 lc rgb 'gray40' title 'Einstein, 2D, unbounded shear: 1 + 2c'"]), ""])
    write(out + ".gp", gp)
    if shutil.which("gnuplot"):
        subprocess.run(["gnuplot", out + ".gp"], check=True)


if __name__ == "__main__":
    main()
