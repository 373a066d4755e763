# Tip screen-out: pad, then a 0.3 slurry of 0.6 mm proppant (bridging below k d_p = 1.8 mm)
# in a 0.5 Pa s gel with leak-off: the proppant front bridges at ~0.8 l, leak-off packs the
# slurry behind the bridge, the front is arrested and the net pressure rises.
name: tip-screenout
fracture: {height: 20.0, plane_strain_modulus: 2.5e10, leakoff_coefficient: 2.0e-4}
injection:
  rate: 0.02
  schedule: [{until: 100.0, concentration: 0.0}, {until: 600.0, concentration: 0.3}]
fluid: {viscosity: 0.5, closure: {model: maron-pierce, c_star: 0.77}}
proppant: {diameter: 6.0e-4, bridging_factor: 3.0, max_concentration: 0.7, on_screenout: continue}
output: {times: [100, 150, 200, 300, 600]}
solver: {cells: 100, rtol: 1.0e-6, atol: 1.0e-10}
