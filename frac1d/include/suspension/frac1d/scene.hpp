// Reading a frac1d scene (YAML) into Params: the one place that sees YAML. Every key is
// described once in frac1d::scene_parameters() (scene_parameters.hpp: name, units, default,
// allowed values, meaning, the /scene attribute), which gives the reading here, the /scene
// attributes of the result file (output.cpp) and the table of keys in frac1d/README.md
// ("Scene keys"). Every key is validated (type, range); unknown keys are errors; messages
// name the file, the key, the bad value and the allowed range (suspension::InputError).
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
  double injection_rate = 0.0;  // injection.rate [m^3/s, one wing]: the rate of every stage
                                // that gives none (Params holds each stage's rate)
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
