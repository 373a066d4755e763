// Reading a frac1d scene (YAML) into Params: the one place that sees YAML. Every key is
// validated (type, range); unknown keys are errors; messages name the file, the key, the
// bad value and the allowed range (suspension::InputError). Keys and units:
//
//   fracture:  {height: m, plane_strain_modulus: Pa, leakoff_coefficient: m/s^0.5 (0)}
//   injection: rate: m^3/s (one wing)
//              schedule: [{until: s, concentration: -, rate: m^3/s (injection.rate)}, ...]
//   fluid:     viscosity: Pa s (mu0)
//              closure: {model: einstein|mooney|maron-pierce|krieger-dougherty|eilers,
//                        c_star: - , A: - (2)}   or   {file: closure.yaml}
//   proppant:  {diameter: m (6e-4), bridging_factor: - (3; 0 = no bridging),
//               max_concentration: - (0.6), bridging_concentration: - (half the first
//               slurry concentration), on_screenout: continue|stop (continue)}
//   output:    {times: [s, ...]}
//   solver:    {cells (200), rtol (1e-6), atol (1e-10), start_time: s (1e-3 x first stage),
//               max_steps (200000), jacobian: bordered|banded, closed_width: m (1e-7),
//               bridging_ramp: - (0.1), proppant_scheme: front-tracking|muscl}
//   name: a label for reports (default: the file's stem)
#pragma once

#include <suspension/frac1d/params.hpp>

#include <filesystem>
#include <string>

namespace suspension::frac1d {

struct Scene {
  Params params;
  std::string name;    // label for reports and plots
  std::string source;  // file path, or "<embedded>"
  std::string text;    // the YAML as read (stored in the result file)
  std::string closure_source;  // "model maron-pierce c*=0.77 A=2" or the closure file path
};

Scene read_scene_file(const std::filesystem::path& path);
// `base` resolves relative closure file paths; `source` names the text in errors.
Scene read_scene_text(const std::string& text, const std::string& source,
                      const std::filesystem::path& base = {});

// Resolve a closure for frac1d: regularised at c_max when its domain ends (c* or the end of
// a table), so that Newton iterates past c_max meet a finite, C1 law.
// The c* a scene's `fluid.closure: {model: NAME}` gets when it gives none: the paper's fits
// (mooney 0.99, maron-pierce 0.77, krieger-dougherty 0.67), GEOS's 0.6 for eilers, the
// published 0.62 (zarraga) and 0.585 (boyer); +inf for einstein and thomas (no c*).
double default_c_star(const std::string& model);

std::shared_ptr<const closure::Closure> prepare_closure(const closure::Closure& law,
                                                        double max_concentration);

}  // namespace suspension::frac1d
