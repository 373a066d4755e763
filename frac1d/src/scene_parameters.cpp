// frac1d's scene keys, described once (scene_parameters.hpp). SI units on every entry; the
// units of a number are also its "<attribute>.units" in /scene. To add a key: its member, one
// entry here, then SUSPENSION_UPDATE_README=1 build/bin/frac1d_scene_parameter_tests.
#include <suspension/core/error.hpp>
#include <suspension/frac1d/scene_parameters.hpp>

#include <cstdint>
#include <limits>
#include <string>

namespace suspension::frac1d {
namespace {

using engine::ParameterType;
using Entry = engine::Parameter<Scene>;
constexpr double inf = std::numeric_limits<double>::infinity();

// Access to a member of Scene::params (the table's P is the Scene, which also holds the keys
// Params has no member for: name, injection.rate).
template <auto Member>
double param_value(const Scene& s) {
  return engine::member_value<Member>(s.params);
}
template <auto Member>
void set_param(Scene& s, double v) {
  engine::set_member<Member>(s.params, v);
}
template <auto Member>
std::int64_t param_integer(const Scene& s) {
  return engine::member_integer<Member>(s.params);
}
template <auto Member>
void set_param_integer(Scene& s, std::int64_t v) {
  engine::set_member_integer<Member>(s.params, v);
}

template <auto Member>
Entry of_params(std::string_view key, ParameterType type, std::string_view attribute,
                std::string_view meaning) {
  Entry e = engine::described<Scene>(key, type, attribute, meaning);
  e.get = &param_value<Member>;
  e.set = &set_param<Member>;
  return e;
}
// A number of Params, written as "<attribute>" with "<attribute>.units" = units.
template <auto Member>
Entry number(std::string_view key, std::string_view units, const yaml::Range& range,
             std::string_view meaning) {
  Entry e = of_params<Member>(key, ParameterType::number, key, meaning);
  e.units = units;
  e.range = range;
  return e;
}
// An integer of Params, written (as the result files always had it) as a double with units.
template <auto Member>
Entry integer(std::string_view key, std::int64_t low, std::int64_t high, std::string_view meaning) {
  Entry e = of_params<Member>(key, ParameterType::integer, key, meaning);
  e.range = yaml::closed(static_cast<double>(low), static_cast<double>(high));
  e.get_integer = &param_integer<Member>;
  e.set_integer = &set_param_integer<Member>;
  e.low = low;
  e.high = high;
  return e.as_number_attribute("1");
}
// An enum of Params chosen by name (`names` in the order of its values), written as the name.
template <auto Member>
Entry choice(std::string_view key, std::vector<std::string_view> names, std::string_view meaning) {
  Entry e = of_params<Member>(key, ParameterType::choice, key, meaning);
  e.choices = std::move(names);
  return e;
}
// A key scene.cpp reads with code of its own (output.cpp writes its attribute). `range`: the
// plain range that code checks, when there is one (allowed_text starts with its text).
Entry structured(std::string_view key, std::string_view default_value, std::string_view units,
                 std::string_view allowed, std::string_view attribute, std::string_view meaning,
                 const yaml::Range& range = {}) {
  Entry e = engine::structured<Scene>(key, default_value, allowed, attribute, meaning).with_units(units);
  e.range = range;
  return e;
}

// "einstein, mooney, ...": the closure library's laws by name.
std::string_view model_names() {
  static const std::string text = [] {
    std::string t;
    for (const std::string& m : closure::analytic_models()) t += (t.empty() ? "" : ", ") + m;
    return t;
  }();
  return text;
}

}  // namespace

const std::vector<Entry>& scene_parameters() {
  using P = Params;
  static const std::vector<Entry> table = {
      engine::text<Scene, &Scene::name>("name", "name", {}, "a label for reports and plots")
          .with_default_text("the file's stem"),
      // fracture
      number<&P::height>("fracture.height", "m", yaml::positive(), "h, the fixed height of the PKN fracture"),
      number<&P::plane_strain_modulus>("fracture.plane_strain_modulus", "Pa", yaml::positive(),
                                       "E' = E/(1 - nu^2) of the rock"),
      number<&P::leakoff_coefficient>("fracture.leakoff_coefficient", "m s^-1/2", yaml::non_negative(),
                                      "Carter's leak-off coefficient C_L; 0: no leak-off"),
      // injection
      engine::number<Scene, &Scene::injection_rate>(
          "injection.rate", "", "m^3/s (one wing)", yaml::non_negative(),
          "the rate of every stage that gives none (into the one wing); > 0 unless the first stage "
          "gives its own (written per stage: injection.schedule.rate)"),
      structured("injection.schedule", "required", "", "a list of stages {until, concentration[, rate]}", "",
                 "the injection schedule: stage k runs from the previous stage's until (t = 0 for the "
                 "first) to its own"),
      structured("injection.schedule[k].until", "required", "s",
                 "(until of the previous stage, inf]; the first stage: (0, inf]", "injection.schedule.until",
                 "the end of stage k (the attribute: one value per stage)"),
      structured("injection.schedule[k].concentration", "0", "1",
                 "[0, 1) and below proppant.max_concentration", "injection.schedule.concentration",
                 "the proppant volume fraction injected in stage k", {0.0, 1.0, false, true}),
      structured("injection.schedule[k].rate", "`injection.rate`", "m^3/s (one wing)",
                 "[0, inf]; > 0 in the first stage", "injection.schedule.rate",
                 "the injection rate of stage k into the one wing", yaml::non_negative()),
      // fluid
      number<&P::viscosity>("fluid.viscosity", "Pa s", yaml::positive(),
                            "mu0 of the carrier fluid: the slurry's viscosity is mu_s(c) = mu0 mu_r(c)"),
      structured("fluid.closure", "{model: maron-pierce}", "",
                 "a map {model: NAME, PARAMETER: value, ...} or {file: PATH}", "fluid.closure",
                 "the relative viscosity mu_r(c) of the slurry, a law of the closure library or a closure "
                 "file (the attribute: the law as used, e.g. `model maron-pierce c*=0.77`)"),
      structured("fluid.closure.model", "maron-pierce", "", model_names(), "",
                 "a law of the closure library (closure::analytic_models()): the paper's, eilers (GEOS) "
                 "and the laws of other codes (thomas: OpenFOAM's slurry law; zarraga; boyer: "
                 "Dontsov-Peirce's)"),
      structured("fluid.closure.c_star", "the law's (see meaning)", "1", "(0, 1]", "",
                 "c*, where mu_r diverges; default (default_c_star): mooney 0.99, maron-pierce 0.77, "
                 "krieger-dougherty 0.67, eilers 0.6 (GEOS), zarraga 0.62, boyer 0.585; accepted and "
                 "ignored by a law without c* (einstein, thomas)",
                 {0.0, 1.0, true, false}),
      structured("fluid.closure.PARAMETER", "the law's (see meaning)", "1", "(0, inf]", "",
                 "the law's other parameters (closure::parameter_defaults): A = 2 (the seed paper's 2D "
                 "Einstein coefficient; accepted and ignored by a law without A), boyer's mu1 0.32, "
                 "mu2 0.7, I0 0.005; any other key is an error",
                 yaml::positive()),
      structured("fluid.closure.file", "(none)", "", "an existing closure file (relative to the scene)", "",
                 "a closure file (suspension closure fit) instead of a model; its valid_range bounds "
                 "where the law holds (closure_valid_max)"),
      // proppant
      number<&P::proppant_diameter>("proppant.diameter", "m", yaml::positive(), "d_p, the proppant diameter"),
      number<&P::bridging_factor>("proppant.bridging_factor", "1", yaml::non_negative(),
                                  "k: proppant bridges where the width w < k d_p; 0: no bridging"),
      number<&P::max_concentration>("proppant.max_concentration", "1", {0.0, 1.0, true, true},
                                    "c_max, the packing limit (0.6: GEOS's default); the closure is "
                                    "regularised above it")
          .with_default_text("min(0.6, 0.99 c*)")
          .with_allowed_text("(0, 1) and below c* of the closure"),
      number<&P::bridging_concentration>("proppant.bridging_concentration", "1", {0.0, 1.0, false, true},
                                         "proppant counts as present (front, bridging) above this "
                                         "concentration (the attribute: the value used)")
          .with_value([](const Scene& s) { return s.params.front_concentration(); })
          .with_range_of([](const Scene& s) { return yaml::Range{0.0, s.params.max_concentration, false, true}; })
          .with_default_text("half the first slurry stage's concentration")
          .with_allowed_text("[0, proppant.max_concentration)"),
      choice<&P::on_screenout>("proppant.on_screenout", {"continue", "stop"},
                               "at a screen-out (packing, bridging): go on, or stop the run"),
      // output
      structured("output.times", "[] (none)", "s", "a list of times in (0, until of the last stage]",
                 "output.times", "the times of the profiles in /profiles (w, c, p, q against x)"),
      // solver
      integer<&P::cells>("solver.cells", 4, 100000, "cells on the scaled coordinate xi = x/l in [0, 1]"),
      number<&P::rtol>("solver.rtol", "1", {1e-14, 0.1, false, false}, "CVODE's relative tolerance"),
      number<&P::atol>("solver.atol", "m^3 (volumes), m (length), s (exposure time)", yaml::positive(),
                       "CVODE's absolute tolerance"),
      number<&P::start_time>("solver.start_time", "s", yaml::non_negative(),
                             "t0 of the similarity initial state (Nordgren's vertex, or Carter's when "
                             "leak-off already dominates at t0); 0: 1e-3 x the first stage's until")
          .with_range_of([](const Scene& s) {
            return yaml::Range{0.0, s.params.schedule.empty() ? inf : s.params.schedule.front().until, false,
                               true};
          })
          .with_allowed_text("[0, until of the first stage)"),
      integer<&P::max_steps>("solver.max_steps", 1, 1000000000, "CVODE's internal steps over the whole run"),
      choice<&P::jacobian>("solver.jacobian", {"bordered", "banded"},
                           "the Newton matrix: banded LU with the rank-2 couplings of l and the front "
                           "speed (bordered), or the band only (banded)"),
      choice<&P::proppant_scheme>("solver.proppant_scheme", {"front-tracking", "muscl"},
                                  "proppant transport: fronts on moving mesh faces (front-tracking), or "
                                  "van Leer limited upwinding on one zone (muscl; README \"Proppant scheme\")"),
      number<&P::closed_width>("solver.closed_width", "m", yaml::positive(),
                               "a cell narrower than this is closed: its leak-off fades out and c is "
                               "taken as M over this width"),
      number<&P::bridging_ramp>("solver.bridging_ramp", "1", {0.0, 10.0, true, false},
                                "proppant passes fully for w >= (1 + ramp) k d_p"),
  };
  return table;
}

const Entry& scene_parameter(std::string_view key) {
  for (const Entry& e : scene_parameters())
    if (e.key == key) return e;
  throw Error("frac1d: no scene key '" + std::string(key) + "' is described (scene_parameters.cpp)");
}

}  // namespace suspension::frac1d
