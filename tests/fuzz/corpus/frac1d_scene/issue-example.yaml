# The scene of issue 4: pad then slurry (0.5), Maron-Pierce c* = 0.77, no leak-off.
fracture: {height: 20.0, plane_strain_modulus: 2.5e10, leakoff_coefficient: 0.0}
injection:
  rate: 0.02                 # m^3/s, one wing
  schedule: [{until: 50.0, concentration: 0.0}, {until: 500.0, concentration: 0.5}]
fluid:
  viscosity: 0.1             # mu0, Pa s
  closure: {model: maron-pierce, c_star: 0.77}   # or {file: path/to/closure.yaml}
proppant: {diameter: 6.0e-4, bridging_factor: 3.0}
output: {times: [10, 50, 100, 500]}
solver: {cells: 200, rtol: 1.0e-6, atol: 1.0e-10}
