# Viscosity closure of a fluid-proppant slurry: mu_s(c) = mu0 * mu_r(c).
# Written by suspension 0.1.0; format: libsuspension/src/closure/README.md

format: suspension-closure/1
model: mooney
parameters:
  c_star: 0.8137305124431767  # critical concentration c*, dimensionless volume (area) fraction
  A: 2  # Einstein coefficient A, dimensionless (2 in 2D, 5/2 in 3D)
dimension: 2D
mu0:
  value: 0.7039284131233718  # base-fluid viscosity
  units: model mass/time (pd, 2D, N = 10000; a fracture code uses its own fluid's mu0 with this mu_r)
fit:
  points: 10
  dof: 9
  chi2: 20.220723301986943
  chi2_per_dof: 2.246747033554105
  aic: 22.220723301986943
  aicc: 22.720723301986943
  bic: 22.52330839498099
  criterion: aicc
  rank: 1
  errors_scaled: true  # covariance multiplied by chi2/dof
  bootstrap: {samples: 1000, seed: 20131010, confidence: 0.95}
  parameters:
    c_star: {value: 0.8137305124431767, stderr: 0.014992051401599966, ci_low: 0.7890488206097869, ci_high: 0.8498668958209621}
  covariance: [0.0002247616052282155]
provenance:
  table: production.h5:/table (fit set 'pd')
  commit: 5a53b1ab693a
  date: 2026-12-13T20:39:40Z
  notes: "suspension campaign production: pd+sph, N = 10000, 5 realizations x 13 concentrations, pd 150000, sph 75000 steps per run; best of 5 models by aicc"
