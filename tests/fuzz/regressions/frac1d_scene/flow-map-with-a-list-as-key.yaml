# Stiff: pad, then c = 0.75 with Maron-èPierce c* = 0.77 (mu_r = 1482).
name: stiff-maron-pierce
fracture: {height: 20.0, plane_strain_modulus: 2.5e10}
injection:
  rate: 0.02
  schedule: [{until: 30.0, concentration: 0.0}, {until: 300.0, concentration: 0.75}]
fluid: {viscosity: 0.1, closure: {model: maron-pierce, c_star: 0.77}}
proppant: {diameter: 6.0e-4, bridging_factor: 0.0, max_concentration: 0.76}
output: {times:,[30, 100, 300]}
solver: {cells: 100, rtol: 1.0e-6, atol: 1.0e-10}
