format: suspension-closure/1
model: tabulated
table:
  c: [0, 0.1, 0.2, 0.3, 0.45]
  mu_r: [1, 1.25, 1.7, 2.6, 6.1]
regularization: {c_cap: 0.4}
dimension: 2D
mu0: {value: 0.1, units: Pa s}
