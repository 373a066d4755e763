# Large leak-off: l(t) -> q0 sqrt(t)/(pi C_L h) = 31.83 m at t = 1e4 s.
name: carter
fracture: {height: 20.0, plane_strain_modulus: 2.5e10, leakoff_coefficient: 1.0e-3}
injection:
  rate: 0.02
  schedule: [{until: 10000.0}]
fluid: {viscosity: 0.1, closure: {model: einstein}}
output: {times: [100, 1000, 10000]}
solver: {cells: 100, rtol: 1.0e-7, atol: 1.0e-10}
