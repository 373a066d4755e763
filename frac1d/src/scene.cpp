// Scene reading (see scene.hpp).
#include <suspension/core/error.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/frac1d/scene.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace suspension::frac1d {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

struct ClosureChoice {
  std::unique_ptr<closure::Closure> law;
  std::string description;
  std::string key;  // where it was given, for errors
  closure::ValidRange range;  // where it holds: the file's valid_range, else the law's domain
};

ClosureChoice read_closure(yaml::Reader& fluid, const std::filesystem::path& base) {
  yaml::Reader node = fluid.child("closure");
  ClosureChoice out;
  out.key = node.key_path();
  if (node.has("file")) {
    const std::string file = node.string_required("file");
    std::filesystem::path path(file);
    if (path.is_relative() && !base.empty()) path = base / path;
    node.finish();
    if (!std::filesystem::exists(path))
      node.fail("file", file, "an existing closure file (relative to the scene)", "does not exist");
    closure::ClosureFile loaded = closure::load(path);
    out.range = closure::valid_range(loaded);
    out.law = std::move(loaded.closure);
    out.description = "file " + path.string();
    return out;
  }
  // Any analytic law of the closure library (closure::analytic_models(): the paper's, eilers,
  // and the laws other codes use: thomas, zarraga, boyer), with its parameters as keys.
  // Defaults: c_star the paper's fit (mooney 0.99, maron-pierce 0.77, krieger-dougherty 0.67),
  // GEOS's 0.6 for eilers, the published 0.62 (zarraga) and 0.585 (boyer); A = 2; boyer's
  // mu1, mu2, I0 the published 0.32, 0.7, 0.005. `c_star` and `A` are accepted (and ignored)
  // for a law without them, as before.
  const std::string model = node.choice("model", "maron-pierce", closure::analytic_models());
  std::vector<closure::Parameter> given;
  for (const closure::Parameter& p : closure::parameter_defaults(model)) {
    const double fallback = p.name == "c_star" ? default_c_star(model) : p.value;
    const yaml::Range range = p.name == "c_star" ? yaml::Range{0.0, 1.0, true, false} : yaml::positive();
    given.push_back({p.name, node.number(p.name, fallback, range)});
  }
  node.accept("A");
  node.accept("c_star");
  node.finish();
  out.law = closure::make(model, given, closure::model_dimension(model));
  out.range = closure::valid_range(*out.law);
  out.description = "model " + model;
  for (const closure::Parameter& p : given) {
    out.description += " " + (p.name == "c_star" ? std::string("c*") : p.name) + "=" + number_text(p.value);
  }
  return out;
}

}  // namespace

double default_c_star(const std::string& model) {
  for (const closure::Parameter& p : closure::parameter_defaults(model)) {
    if (p.name != "c_star") continue;
    if (!std::isnan(p.value)) return p.value;  // zarraga, boyer: the published values
    return model == "eilers" ? 0.6
           : model == "krieger-dougherty" ? 0.67
           : model == "mooney" ? 0.99 : 0.77;
  }
  return inf;
}

std::shared_ptr<const closure::Closure> prepare_closure(const closure::Closure& law,
                                                        double max_concentration) {
  if (std::isfinite(law.domain_end())) return law.regularized(max_concentration);
  return law.clone();
}

Scene read_scene_text(const std::string& text, const std::string& source,
                      const std::filesystem::path& base) {
  yaml::Reader root = yaml::Reader::load_string(text, source);
  Scene scene;
  scene.source = source;
  scene.text = text;
  Params& p = scene.params;
  scene.name = root.string("name", std::filesystem::path(source).stem().string());

  yaml::Reader fracture = root.child("fracture");
  p.height = fracture.number("height", p.height, yaml::positive());
  p.plane_strain_modulus = fracture.number("plane_strain_modulus", p.plane_strain_modulus,
                                           yaml::positive());
  p.leakoff_coefficient = fracture.number("leakoff_coefficient", 0.0, yaml::non_negative());
  fracture.finish();

  yaml::Reader injection = root.child("injection");
  const double rate = injection.number("rate", 0.0, yaml::non_negative());
  std::vector<yaml::Reader> stages = injection.sequence("schedule");
  double previous = 0.0;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    yaml::Reader& s = stages[k];
    Stage stage;
    stage.until = s.number_required("until", {previous, inf, true, false});
    stage.concentration = s.number("concentration", 0.0, {0.0, 1.0, false, true});
    stage.rate = s.number("rate", rate, yaml::non_negative());
    if (k == 0 && !(stage.rate > 0)) {
      if (s.has("rate"))
        s.fail("rate", number_text(stage.rate), "(0, inf)", "must be > 0 in the first stage");
      injection.fail("rate", number_text(rate), "(0, inf)",
                     "must be > 0 (or give the first stage its own rate)");
    }
    s.finish();
    previous = stage.until;
    p.schedule.push_back(stage);
  }
  if (p.schedule.empty()) {
    injection.fail("schedule", "<absent>", "a list of {until, concentration[, rate]}",
                   "is required");
  }
  injection.finish();

  yaml::Reader fluid = root.child("fluid");
  p.viscosity = fluid.number("viscosity", p.viscosity, yaml::positive());
  ClosureChoice law = read_closure(fluid, base);
  fluid.finish();
  scene.closure_source = law.description;
  p.closure_label = law.law->model();

  yaml::Reader proppant = root.child("proppant");
  p.proppant_diameter = proppant.number("diameter", p.proppant_diameter, yaml::positive());
  p.bridging_factor = proppant.number("bridging_factor", p.bridging_factor, yaml::non_negative());
  const double c_star = law.law->domain_end();
  p.max_concentration = proppant.number("max_concentration", std::min(0.6, 0.99 * c_star),
                                        {0.0, 1.0, true, true});
  if (!(p.max_concentration < c_star))
    proppant.fail("max_concentration", number_text(p.max_concentration),
                  "(0, c*) with c* = " + number_text(c_star) + " of the closure",
                  "must be below the closure's c*");
  p.bridging_concentration =
      proppant.number("bridging_concentration", 0.0, {0.0, p.max_concentration, false, true});
  p.on_screenout = proppant.choice("on_screenout", "continue", {"continue", "stop"}) == "stop"
                       ? ScreenoutAction::stop
                       : ScreenoutAction::keep_going;
  proppant.finish();
  for (std::size_t k = 0; k < p.schedule.size(); ++k) {
    if (!(p.schedule[k].concentration < p.max_concentration))
      stages[k].fail("concentration", number_text(p.schedule[k].concentration),
                     "[0, " + number_text(p.max_concentration) + ") (below proppant.max_concentration)",
                     "is too high");
  }
  p.closure = prepare_closure(*law.law, p.max_concentration);
  p.closure_valid_range = law.range;

  yaml::Reader output = root.child("output");
  p.output_times = output.numbers("times", {}, {0.0, p.end_time(), true, false});
  output.finish();

  yaml::Reader solver = root.child("solver");
  p.cells = static_cast<int>(solver.integer("cells", p.cells, 4, 100000));
  p.rtol = solver.number("rtol", p.rtol, {1e-14, 0.1, false, false});
  p.atol = solver.number("atol", p.atol, yaml::positive());
  p.start_time = solver.number("start_time", 0.0, {0.0, p.schedule.front().until, false, true});
  p.max_steps = static_cast<long>(solver.integer("max_steps", p.max_steps, 1, 1000000000));
  p.jacobian = solver.choice("jacobian", "bordered", {"bordered", "banded"}) == "banded"
                   ? JacobianMode::banded
                   : JacobianMode::bordered;
  p.proppant_scheme =
      solver.choice("proppant_scheme", "front-tracking", {"front-tracking", "muscl"}) == "muscl"
          ? ProppantScheme::muscl
          : ProppantScheme::front_tracking;
  p.closed_width = solver.number("closed_width", p.closed_width, yaml::positive());
  p.bridging_ramp = solver.number("bridging_ramp", p.bridging_ramp, {0.0, 10.0, true, false});
  solver.finish();
  root.finish();
  p.validate();
  return scene;
}

Scene read_scene_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError(path.string(), "<file>", path.string(), "a readable scene file",
                     "cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return read_scene_text(text.str(), path.string(), path.parent_path());
}

}  // namespace suspension::frac1d
