// The embedded default scene of `frac1d run` (no scene given): a field-like pad-then-slurry
// treatment, run once per closure (frac1d/README.md "The default scene").
#pragma once

namespace suspension::frac1d {

// Field-like, SI: a 20 m high PKN fracture in 25 GPa rock with Carter leak-off 5e-5 m/s^0.5,
// 0.04 m^3/s into one wing (0.08 total, ~30 bbl/min), a 0.2 Pa s gel: 10 min of pad, then a
// 0.1 -> 0.25 -> 0.4 proppant ramp of 30/50-mesh sand (0.6 mm), where the closures part:
// mu_r(0.4) = 1.8 (Einstein, A = 2), 3.4 (Krieger-Dougherty, 0.67), 4.3 (Maron-Pierce, 0.77).
inline constexpr const char* default_scene_yaml = R"(# frac1d default scene: pad, then a proppant ramp
name: default
fracture: {height: 20.0, plane_strain_modulus: 2.5e10, leakoff_coefficient: 5.0e-5}
injection:
  rate: 0.04                                   # m^3/s into the one wing
  schedule:
    - {until: 600.0,  concentration: 0.0}      # pad
    - {until: 1200.0, concentration: 0.1}
    - {until: 1800.0, concentration: 0.25}
    - {until: 2400.0, concentration: 0.4}
fluid:
  viscosity: 0.2                               # Pa s, crosslinked gel
  closure: {model: maron-pierce, c_star: 0.77} # replaced per run
proppant: {diameter: 6.0e-4, bridging_factor: 3.0, max_concentration: 0.6}
output: {times: [300, 600, 1200, 1800, 2400]}
solver: {cells: 200, rtol: 1.0e-6, atol: 1.0e-10}
)";

}  // namespace suspension::frac1d
