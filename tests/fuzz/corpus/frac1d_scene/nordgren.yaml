# Nordgren's verification problem: clean fluid, no leak-off; compare with
# l = 0.6646 (E' q0^3/(2 mu h^4))^(1/5) t^(4/5) = 38.1714 m and
# w(0) = 2.5435 (2 mu q0^2/(E' h))^(1/5) t^(1/5) = 4.42842 mm at t = 100 s.
name: nordgren
fracture: {height: 20.0, plane_strain_modulus: 2.5e10}
injection:
  rate: 0.02
  schedule: [{until: 100.0, concentration: 0.0}]
fluid: {viscosity: 0.1, closure: {model: einstein}}
output: {times: [1, 10, 100]}
solver: {cells: 200, rtol: 1.0e-9, atol: 1.0e-13, start_time: 0.01}
