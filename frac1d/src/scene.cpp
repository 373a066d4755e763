// Scene reading (see scene.hpp).
#include <suspension/core/error.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/frac1d/scene.hpp>
#include <suspension/frac1d/scene_parameters.hpp>
#include <suspension/engine/parameter_reader.hpp>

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
    const yaml::Range range =
        scene_parameter(p.name == "c_star" ? "fluid.closure.c_star" : "fluid.closure.PARAMETER").range;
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

// Every described key of `group` ("" for the keys of the root map) in table order; the
// group's map itself is finished by the caller (after its structured keys).
void read_group(yaml::Reader& reader, const std::string& group, Scene& scene) {
  for (const auto& e : scene_parameters()) {
    const std::string key(e.key);
    const auto dot = key.find('.');
    const std::string in = dot == std::string::npos ? "" : key.substr(0, dot);
    if (in != group) continue;
    const std::string name = dot == std::string::npos ? key : key.substr(dot + 1);
    if (name.find_first_of(".[") != std::string::npos) continue;  // a key of a sub-map or list
    engine::read_parameter(reader, name, e, scene);  // the reader PD and SPH use (parameter_reader.hpp)
  }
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
  // The keys in table order (scene_parameters.cpp); the structured ones, and the checks that
  // need the closure, by the code here.
  yaml::Reader root = yaml::Reader::load_string(text, source);
  Scene scene;
  scene.source = source;
  scene.text = text;
  Params& p = scene.params;
  scene.name = std::filesystem::path(source).stem().string();  // the default of `name`
  read_group(root, "", scene);

  yaml::Reader fracture = root.child("fracture");
  read_group(fracture, "fracture", scene);
  fracture.finish();

  yaml::Reader injection = root.child("injection");
  read_group(injection, "injection", scene);
  const double rate = scene.injection_rate;
  std::vector<yaml::Reader> stages = injection.sequence("schedule");
  const yaml::Range concentration_range = scene_parameter("injection.schedule[k].concentration").range;
  const yaml::Range rate_range = scene_parameter("injection.schedule[k].rate").range;
  double previous = 0.0;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    yaml::Reader& s = stages[k];
    Stage stage;
    stage.until = s.number_required("until", {previous, inf, true, false});
    stage.concentration = s.number("concentration", 0.0, concentration_range);
    stage.rate = s.number("rate", rate, rate_range);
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
  read_group(fluid, "fluid", scene);
  ClosureChoice law = read_closure(fluid, base);
  fluid.finish();
  scene.closure_source = law.description;
  p.closure_label = law.law->model();

  yaml::Reader proppant = root.child("proppant");
  const double c_star = law.law->domain_end();
  p.max_concentration = std::min(0.6, 0.99 * c_star);  // the default of proppant.max_concentration
  read_group(proppant, "proppant", scene);
  if (!(p.max_concentration < c_star))
    proppant.fail("max_concentration", number_text(p.max_concentration),
                  "(0, c*) with c* = " + number_text(c_star) + " of the closure",
                  "must be below the closure's c*");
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
  read_group(output, "output", scene);
  p.output_times = output.numbers("times", {}, {0.0, p.end_time(), true, false});
  output.finish();

  yaml::Reader solver = root.child("solver");
  read_group(solver, "solver", scene);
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
