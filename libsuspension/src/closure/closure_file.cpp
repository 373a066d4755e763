// The closure file (YAML): reading with validation, writing atomically.
// Format (README "Closure file"):
//   format: suspension-closure/1            optional; the only version so far
//   model: maron-pierce                     einstein | mooney | maron-pierce |
//                                           krieger-dougherty | eilers | thomas |
//                                           zarraga | boyer | tabulated
//   parameters: {c_star: 0.77, A: 2}        the law's parameters (A defaults to the
//                                           dimension's Einstein coefficient; zarraga's
//                                           and boyer's c*, boyer's mu1, mu2, I0 have
//                                           published defaults)
//   dimension: 2D                           2D | 3D (or 2 | 3); default: the model's
//   concentration_axis: nominal             nominal | effective (default nominal)
//   valid_range: [0.05, 0.6]                where the closure holds (default: its domain)
//   mu0: {value: 1.0e-3, units: Pa s}       base-fluid viscosity (required)
//   regularization: {c_cap: 0.7}            optional, 0 < c_cap < c*
//   table: {c: [...], mu_r: [...]}          model tabulated only
//   fit: {...}                              optional fit statistics
//   provenance: {table, commit, date, notes}
#include <suspension/closure.hpp>
#include <suspension/io/atomic_file.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/version.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "format.hpp"
#include "laws.hpp"
#include "tabulated.hpp"

namespace suspension::closure {
namespace {

constexpr const char* kFormat = "suspension-closure/1";
const yaml::Range kPositive{0.0, std::numeric_limits<double>::infinity(), true, true};
const yaml::Range kAny{-std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::infinity(), false, false};

// A number as YAML text: shortest round-trip form, YAML's spelling of inf/nan.
std::string yaml_number(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return detail::format_number(value);
}

YAML::Emitter& number(YAML::Emitter& out, double value) { return out << yaml_number(value); }

void number_list(YAML::Emitter& out, const std::vector<double>& values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (double v : values) number(out, v);
  out << YAML::EndSeq;
}

std::string parameter_comment(const std::string& model, const std::string& name) {
  if (name == "c_star") return "critical concentration c*, dimensionless volume (area) fraction";
  if (name == "A") return "Einstein coefficient A, dimensionless (2 in 2D, 5/2 in 3D)";
  if (const detail::Law* law = detail::find_law(model)) {
    for (const detail::ShapeParameter& p : law->shape) {
      if (name == p.name) return p.comment;
    }
  }
  return "dimensionless";
}

bool close(double a, double b, double relative) {
  return std::fabs(a - b) <= relative * std::max({std::fabs(a), std::fabs(b), 1e-300});
}

// The statistics that follow from the others: (key, written value, implied value).
struct Implied {
  std::string key;
  double written, implied;
};
std::vector<Implied> implied_statistics(const FitStatistics& s) {
  std::vector<Implied> list;
  const double k = static_cast<double>(s.parameter_names.size());
  const double n = s.points;
  if (s.dof > 0) list.push_back({"chi2_per_dof", s.chi2_per_dof, s.chi2 / s.dof});
  list.push_back({"aic", s.aic, s.chi2 + 2.0 * k});
  if (n - k - 1 > 0) list.push_back({"aicc", s.aicc, s.chi2 + 2.0 * k + 2.0 * k * (k + 1) / (n - k - 1)});
  list.push_back({"bic", s.bic, s.chi2 + k * std::log(n)});
  const std::size_t kk = s.parameter_names.size();
  if (s.covariance.size() == kk * kk) {
    for (std::size_t j = 0; j < kk; ++j) {
      if (j < s.parameter_stderr.size() && !std::isnan(s.parameter_stderr[j])) {
        list.push_back({"parameters." + s.parameter_names[j] + ".stderr", s.parameter_stderr[j],
                        std::sqrt(std::max(s.covariance[j * kk + j], 0.0))});
      }
    }
  }
  return list;
}

FitStatistics read_fit(yaml::Reader& fit, const std::vector<Parameter>& law_parameters) {
  FitStatistics s;
  s.points = static_cast<int>(fit.integer_required("points", 1, 1000000000));
  s.dof = static_cast<int>(fit.integer_required("dof", 0, s.points));
  s.chi2 = fit.number_required("chi2", yaml::non_negative());
  s.chi2_per_dof = fit.number("chi2_per_dof", s.dof > 0 ? s.chi2 / s.dof : 0.0,
                              yaml::non_negative());
  s.aic = fit.number_required("aic", kAny);
  const bool has_aicc = fit.has("aicc");
  s.aicc = fit.number("aicc", s.aic, kAny);  // absent: computed below, once k is known
  s.bic = fit.number_required("bic", kAny);
  s.criterion = fit.choice("criterion", "aicc", {"aicc", "aic", "bic"});
  s.rank = static_cast<int>(fit.integer("rank", 0, 0, 1000));
  s.errors_scaled = fit.boolean("errors_scaled", false);
  auto bootstrap = fit.child("bootstrap");
  s.bootstrap_samples = static_cast<int>(bootstrap.integer("samples", 0, 0, 100000000));
  s.seed = static_cast<long long>(bootstrap.integer("seed", 0, 0));
  s.confidence = bootstrap.number("confidence", 0.95, {0.0, 1.0, true, true});
  bootstrap.finish();

  auto parameters = fit.child("parameters");
  for (const Parameter& p : law_parameters) {
    parameters.accept(p.name);
    if (!parameters.has(p.name)) continue;  // a parameter held fixed in the fit
    auto entry = parameters.child(p.name);
    s.parameter_names.push_back(p.name);
    s.parameter_values.push_back(entry.number_required("value", kAny));
    // An error is finite and >= 0; absent when unknown (never written as nan).
    const yaml::Range error_range{0.0, std::numeric_limits<double>::infinity(), false, true};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.parameter_stderr.push_back(entry.number("stderr", nan, error_range));
    s.parameter_systematic.push_back(entry.number("systematic", nan, error_range));
    const yaml::Range finite{-std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::infinity(), true, true};
    s.ci_low.push_back(entry.number("ci_low", nan, finite));
    s.ci_high.push_back(entry.number("ci_high", nan, finite));
    if (!std::isnan(s.ci_low.back()) && !std::isnan(s.ci_high.back()) &&
        !(s.ci_low.back() <= s.ci_high.back())) {
      entry.fail("ci_high", yaml_number(s.ci_high.back()),
                 ">= ci_low = " + yaml_number(s.ci_low.back()), "is below the interval's low end");
    }
    entry.finish();
    if (std::fabs(s.parameter_values.back() - p.value) > 1e-12 * std::fabs(p.value)) {
      entry.fail("value", yaml_number(s.parameter_values.back()), yaml_number(p.value),
                 "differs from the law's parameter '" + p.name + "'");
    }
  }
  parameters.finish();  // a name that is not a parameter of the law is an unknown key
  const std::size_t k = s.parameter_names.size();
  s.covariance = fit.numbers("covariance", {}, kAny);
  if (!s.covariance.empty() && s.covariance.size() != k * k) {
    fit.fail("covariance", std::to_string(s.covariance.size()) + " numbers",
             std::to_string(k * k) + " numbers (k x k, row-major, k = fitted parameters)",
             "has the wrong size");
  }
  for (std::size_t j = 0; j < k && s.covariance.size() == k * k; ++j) {
    const double variance = s.covariance[j * k + j];
    if (!(variance >= 0.0) || !std::isfinite(variance)) {
      fit.fail("covariance", yaml_number(variance),
               "a finite variance >= 0 on the diagonal (entry " + std::to_string(j * k + j) + ")",
               "is not a variance");
    }
  }
  const int fitted = static_cast<int>(k);
  if (!has_aicc) {
    const int room = s.points - fitted - 1;
    s.aicc = room > 0 ? s.aic + 2.0 * fitted * (fitted + 1) / room
                      : std::numeric_limits<double>::infinity();
  }
  if (s.dof != s.points - fitted) {
    fit.fail("dof", std::to_string(s.dof),
             std::to_string(s.points - fitted) + " (points - fitted parameters = " +
                 std::to_string(s.points) + " - " + std::to_string(fitted) + ")",
             "is inconsistent with points and the fitted parameters");
  }
  // Statistics implied by the others: a mismatch beyond 1 % is not rounding (every value
  // here written with 3 or more digits), so the file contradicts itself.
  for (const Implied& i : implied_statistics(s)) {
    if (std::isfinite(i.written) && std::isfinite(i.implied) && !close(i.written, i.implied, 0.01)) {
      fit.fail(i.key, yaml_number(i.written),
               yaml_number(i.implied) + " within 1 % (what the other statistics imply)",
               "is inconsistent with the fit's other statistics");
    }
  }
  fit.finish();
  return s;
}

ClosureFile read(yaml::Reader& root) {
  ClosureFile file;
  const std::string format = root.choice("format", kFormat, {kFormat});
  (void)format;
  std::vector<std::string> models = analytic_models();
  models.emplace_back("tabulated");
  if (!root.has("model")) root.fail("model", "<absent>", "one of the models", "is required");
  const std::string model = root.choice("model", "", models);
  const std::string dimension =
      root.choice("dimension", to_string(model_dimension(model)), {"2D", "3D", "2", "3"});
  file.dimension = dimension == "2D" || dimension == "2" ? Dimension::two : Dimension::three;
  file.concentration_axis =
      root.choice("concentration_axis", "nominal", {"nominal", "effective"}) == "effective"
          ? ConcentrationAxis::effective
          : ConcentrationAxis::nominal;

  auto mu0 = root.child("mu0");
  if (!root.has("mu0")) {
    root.fail("mu0", "<absent>", "a map {value: <viscosity>, units: <text>}",
              "is required (the base-fluid viscosity, e.g. {value: 1.0e-3, units: Pa s})");
  }
  file.mu0 = mu0.number_required("value", kPositive);
  file.mu0_units = mu0.string_required("units");
  if (file.mu0_units.empty()) mu0.fail("units", "''", "a units text such as 'Pa s'", "is empty");
  mu0.finish();

  if (model == "tabulated") {
    if (root.has("parameters")) {
      root.fail("parameters", "<a map>", "no parameters (the table is the law)",
                "is not allowed for model tabulated");
    }
    auto table = root.child("table");
    if (!root.has("table")) {
      root.fail("table", "<absent>", "a map {c: [...], mu_r: [...]}",
                "is required for model tabulated");
    }
    std::vector<double> c = table.numbers("c", {}, kAny);
    std::vector<double> mu_r = table.numbers("mu_r", {}, kAny);
    table.finish();
    file.closure = detail::make_tabulated(std::move(c), std::move(mu_r), root.file());
  } else {
    if (root.has("table")) {
      root.fail("table", "<a map>", "only with model: tabulated",
                "is not allowed for model " + model);
    }
    detail::law_of(model, root.file());
    auto parameters = root.child("parameters");
    std::vector<Parameter> values;
    for (const Parameter& p : parameter_defaults(model, file.dimension)) {
      if (std::isnan(p.value)) {
        if (!root.has("parameters")) {
          root.fail("parameters", "<absent>", "a map {" + p.name + ": <value> ...}",
                    "is required for model " + model);
        }
        values.push_back({p.name, parameters.number_required(p.name, kPositive)});
      } else {
        values.push_back({p.name, parameters.number(p.name, p.value, kPositive)});
      }
    }
    parameters.finish();
    file.closure = make(model, values, file.dimension);
  }

  if (root.has("regularization")) {
    auto regularization = root.child("regularization");
    const double domain = file.closure->critical_concentration();
    const bool table = model == "tabulated";
    const double c_cap = regularization.number_required(
        "c_cap", {0.0, domain, true, !table});
    regularization.finish();
    file.closure = file.closure->regularized(c_cap);
  } else {
    root.accept("regularization");
  }

  if (root.has("valid_range")) {
    const ValidRange domain = valid_range(*file.closure);
    const std::vector<double> range = root.numbers("valid_range", {}, kAny);
    const std::string allowed = "[lo, hi] with 0 <= lo < hi <= " + yaml_number(domain.hi) +
                                " (the closure's domain)";
    std::string text = "[";
    for (std::size_t i = 0; i < range.size(); ++i) text += (i ? ", " : "") + yaml_number(range[i]);
    text += "]";
    if (range.size() != 2) root.fail("valid_range", text, allowed, "is not a pair [lo, hi]");
    if (!(range[0] >= 0.0 && range[0] < range[1] && range[1] <= domain.hi) ||
        !std::isfinite(range[1])) {
      root.fail("valid_range", text, allowed, "is not a range inside the closure's domain");
    }
    file.valid_range = ValidRange{range[0], range[1]};
  } else {
    root.accept("valid_range");
  }

  if (root.has("fit")) {
    auto fit = root.child("fit");
    file.fit = read_fit(fit, file.closure->parameters());
  } else {
    root.accept("fit");
  }

  auto provenance = root.child("provenance");
  file.provenance.table = provenance.string("table", "");
  file.provenance.commit = provenance.string("commit", "");
  file.provenance.date = provenance.string("date", "");
  file.provenance.notes = provenance.string("notes", "");
  provenance.finish();
  root.finish();
  return file;
}

}  // namespace

ClosureFile load(const std::filesystem::path& path) {
  auto root = yaml::Reader::load_file(path);
  return read(root);
}

ClosureFile load_string(const std::string& yaml_text, const std::string& name) {
  auto root = yaml::Reader::load_string(yaml_text, name);
  return read(root);
}

std::string to_yaml(const ClosureFile& file) {
  if (!file.closure) throw Error("closure file: no closure to write");
  const Closure& closure = *file.closure;
  YAML::Emitter out;
  out << YAML::Comment("Viscosity closure of a fluid-proppant slurry: mu_s(c) = mu0 * mu_r(c).") 
      << YAML::Newline
      << YAML::Comment(std::string("Written by suspension ") + suspension::version +
                       "; format: libsuspension/src/closure/README.md")
      << YAML::Newline;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kFormat;
  out << YAML::Key << "model" << YAML::Value << closure.model();
  const std::vector<Parameter> parameters = closure.parameters();
  if (!parameters.empty()) {
    out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
    for (const Parameter& p : parameters) {
      out << YAML::Key << p.name << YAML::Value;
      number(out, p.value) << YAML::Comment(parameter_comment(closure.model(), p.name));
    }
    out << YAML::EndMap;
  }
  out << YAML::Key << "dimension" << YAML::Value << to_string(file.dimension)
      << YAML::Comment(file.dimension == Dimension::two ? "c is an area fraction (discs)"
                                                        : "c is a volume fraction (spheres)");
  out << YAML::Key << "concentration_axis" << YAML::Value << to_string(file.concentration_axis);
  if (file.valid_range) {
    out << YAML::Key << "valid_range" << YAML::Value;
    number_list(out, {file.valid_range->lo, file.valid_range->hi});
    out << YAML::Comment("c where the closure holds (the data it was fitted to)");
  }
  out << YAML::Key << "mu0" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "value" << YAML::Value;
  number(out, file.mu0) << YAML::Comment("base-fluid viscosity");
  out << YAML::Key << "units" << YAML::Value << file.mu0_units << YAML::EndMap;
  if (closure.regularization()) {
    out << YAML::Key << "regularization" << YAML::Value << YAML::BeginMap << YAML::Key
        << "c_cap" << YAML::Value;
    number(out, closure.regularization()->c_cap)
        << YAML::Comment("tangent-line continuation above c_cap (dimensionless)");
    out << YAML::EndMap;
  }
  const Table nodes = table(closure);
  if (!nodes.c.empty()) {
    out << YAML::Key << "table" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "c" << YAML::Value;
    number_list(out, nodes.c);
    out << YAML::Key << "mu_r" << YAML::Value;
    number_list(out, nodes.mu_r);
    out << YAML::EndMap;
  }
  if (file.fit) {
    const FitStatistics& s = *file.fit;
    out << YAML::Key << "fit" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "points" << YAML::Value << s.points;
    out << YAML::Key << "dof" << YAML::Value << s.dof;
    out << YAML::Key << "chi2" << YAML::Value;
    number(out, s.chi2);
    out << YAML::Key << "chi2_per_dof" << YAML::Value;
    number(out, s.chi2_per_dof);
    out << YAML::Key << "aic" << YAML::Value;
    number(out, s.aic);
    out << YAML::Key << "aicc" << YAML::Value;
    number(out, s.aicc);
    out << YAML::Key << "bic" << YAML::Value;
    number(out, s.bic);
    out << YAML::Key << "criterion" << YAML::Value << (s.criterion.empty() ? "aicc" : s.criterion);
    out << YAML::Key << "rank" << YAML::Value << s.rank;
    out << YAML::Key << "errors_scaled" << YAML::Value << s.errors_scaled
        << YAML::Comment(s.errors_scaled ? "covariance multiplied by chi2/dof"
                                         : "sigma taken as absolute errors");
    out << YAML::Key << "bootstrap" << YAML::Value << YAML::Flow << YAML::BeginMap
        << YAML::Key << "samples" << YAML::Value << s.bootstrap_samples << YAML::Key << "seed"
        << YAML::Value << s.seed << YAML::Key << "confidence" << YAML::Value
        << yaml_number(s.confidence) << YAML::EndMap;
    out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
    for (std::size_t i = 0; i < s.parameter_names.size(); ++i) {
      out << YAML::Key << s.parameter_names[i] << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "value" << YAML::Value << yaml_number(s.parameter_values[i]);
      // Unknown errors (a singular covariance, no bootstrap) are left out, not written as nan.
      const auto optional = [&](const char* key, const std::vector<double>& values) {
        if (i < values.size() && !std::isnan(values[i])) {
          out << YAML::Key << key << YAML::Value << yaml_number(values[i]);
        }
      };
      optional("stderr", s.parameter_stderr);
      optional("systematic", s.parameter_systematic);
      optional("ci_low", s.ci_low);
      optional("ci_high", s.ci_high);
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
    bool finite_covariance = !s.covariance.empty();
    for (double v : s.covariance) finite_covariance = finite_covariance && std::isfinite(v);
    if (finite_covariance) {
      out << YAML::Key << "covariance" << YAML::Value;
      number_list(out, s.covariance);
    }
    out << YAML::EndMap;
  }
  out << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "table" << YAML::Value << file.provenance.table;
  out << YAML::Key << "commit" << YAML::Value << file.provenance.commit;
  out << YAML::Key << "date" << YAML::Value << file.provenance.date;
  if (!file.provenance.notes.empty()) {
    out << YAML::Key << "notes" << YAML::Value << file.provenance.notes;
  }
  out << YAML::EndMap;
  out << YAML::EndMap;
  if (!out.good()) throw Error("closure file: cannot write YAML: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

ValidRange valid_range(const ClosureFile& file) {
  if (file.valid_range) return *file.valid_range;
  if (!file.closure) throw Error("closure file: no closure");
  return valid_range(*file.closure);
}

std::vector<std::string> fit_inconsistencies(const FitStatistics& fit) {
  std::vector<std::string> messages;
  for (const Implied& i : implied_statistics(fit)) {
    if (std::isfinite(i.written) && std::isfinite(i.implied) && !close(i.written, i.implied, 1e-9)) {
      messages.push_back("fit." + i.key + " = " + yaml_number(i.written) +
                         " but the other statistics imply " + yaml_number(i.implied) +
                         " (relative difference " +
                         detail::format_number(std::fabs(i.written - i.implied) /
                                               std::max(std::fabs(i.implied), 1e-300)) +
                         ")");
    }
  }
  return messages;
}

void save(const ClosureFile& file, const std::filesystem::path& path) {
  write_text_atomically(path, to_yaml(file));
}

}  // namespace suspension::closure
