// The edge contract of every closure (Closure::evaluate, regularized) and the analytic
// closures built by make(). See closure.hpp and README.md.
//
// Regularisation (README "Past c*"): for c > c_cap the law is replaced by its tangent at
// c_cap, mu_r(c) = mu_r(c_cap) + mu_r'(c_cap) (c - c_cap). Value and slope match at the cap
// (C1), the continuation is finite and increasing for every c >= 0, and its slope never
// exceeds the slope at the cap, so a fracture solver's Jacobian stays bounded.
#include <suspension/closure.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "format.hpp"
#include "laws.hpp"

namespace suspension::closure {

double einstein_coefficient(Dimension d) { return d == Dimension::two ? 2.0 : 2.5; }

std::string to_string(Dimension d) { return d == Dimension::two ? "2D" : "3D"; }

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// A closure given by one row of the law table and its parameters.
class AnalyticClosure final : public Closure {
 public:
  AnalyticClosure(const detail::Law& law, double c_star, double A,
                  const detail::ShapeValues& shape)
      : law_(&law),
        c_star_(law.uses_c_star ? c_star : infinity),
        A_(law.uses_A ? A : 0.0),
        shape_(shape) {}

  std::string model() const override { return law_->name; }
  double critical_concentration() const override { return c_star_; }
  double einstein_coefficient() const override { return evaluate_law(0.0).derivative; }
  std::vector<Parameter> parameters() const override {
    std::vector<Parameter> list;
    if (law_->uses_c_star) list.push_back({"c_star", c_star_});
    if (law_->uses_A) list.push_back({"A", A_});
    for (std::size_t i = 0; i < law_->shape.size(); ++i) {
      list.push_back({law_->shape[i].name, shape_[i]});
    }
    return list;
  }
  std::unique_ptr<Closure> clone() const override {
    return std::make_unique<AnalyticClosure>(*this);
  }

 protected:
  Value evaluate_law(double c) const override {
    const LawDerivatives d = law_->evaluate(c, c_star_, A_, shape_);
    return {d.value, d.d_c};
  }
  bool in_law_domain(double c) const override { return c < c_star_; }

 private:
  const detail::Law* law_;
  double c_star_;  // +inf for einstein and thomas
  double A_;       // 0 where the law has no A
  detail::ShapeValues shape_;  // boyer's mu1, mu2, I0
};

void check_parameter(const std::string& key, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InputError("<arguments>", key, detail::format_number(value), "(0, inf), finite",
                     "is not a positive finite number");
  }
}

}  // namespace

Value Closure::evaluate(double c) const {
  if (!std::isfinite(c) || c < 0.0) {
    throw DomainError("closure '" + model() + "': c = " + detail::format_number(c) +
                      " is not a concentration; allowed: finite c >= 0");
  }
  if (regularization_ && c > regularization_->c_cap) {
    return {cap_.relative_viscosity + cap_.derivative * (c - regularization_->c_cap),
            cap_.derivative};
  }
  if (!in_law_domain(c)) {
    const bool table = model() == "tabulated";
    throw DomainError("closure '" + model() + "': c = " + detail::format_number(c) +
                      " is outside its domain [0, " +
                      detail::format_number(critical_concentration()) + (table ? "]" : ")") +
                      (table ? " (the table ends there)" : " (c* is where the law diverges)") +
                      "; regularise it above a cap c_cap < c* to evaluate it past that");
  }
  const Value v = evaluate_law(c);
  if (!std::isfinite(v.relative_viscosity) || !std::isfinite(v.derivative)) {
    // Only a law that grows faster than any power (mooney) overflows before c*.
    throw DomainError("closure '" + model() + "': at c = " + detail::format_number(c) +
                      " mu_r or its derivative overflows double precision (c* = " +
                      detail::format_number(critical_concentration()) +
                      "); regularise the law below this c");
  }
  return v;
}

double Closure::domain_end() const {
  return regularization_ ? infinity : critical_concentration();
}

std::unique_ptr<Closure> Closure::regularized(double c_cap) const {
  if (!std::isfinite(c_cap) || c_cap <= 0.0 || !in_law_domain(c_cap)) {
    const bool table = model() == "tabulated";
    throw InputError("<arguments>", "c_cap", detail::format_number(c_cap),
                     "(0, " + detail::format_number(critical_concentration()) +
                         (table ? "] (the tabulated range)" : ") (below c* of " + model() + ")"),
                     "is not a valid regularisation cap");
  }
  const Value cap = evaluate_law(c_cap);
  if (!std::isfinite(cap.relative_viscosity) || !std::isfinite(cap.derivative)) {
    throw InputError("<arguments>", "c_cap", detail::format_number(c_cap),
                     "a cap where mu_r and its slope are finite in double precision",
                     "is too close to c* of " + model() + " (mu_r overflows there)");
  }
  std::unique_ptr<Closure> copy = clone();
  copy->regularization_ = Regularization{c_cap};
  copy->cap_ = cap;
  return copy;
}

const std::vector<std::string>& analytic_models() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> list;
    for (const detail::Law& law : detail::laws()) list.emplace_back(law.name);
    return list;
  }();
  return names;
}

const std::vector<std::string>& default_fit_models() {
  static const std::vector<std::string> names{"einstein", "mooney", "maron-pierce",
                                              "krieger-dougherty", "eilers"};
  return names;
}

std::unique_ptr<Closure> make(const std::string& model, double c_star, double A) {
  const detail::Law& law = detail::law_of(model);
  if (law.uses_c_star) check_parameter("c_star", c_star);
  if (law.uses_A) check_parameter("A", A);
  return std::make_unique<AnalyticClosure>(law, c_star, A, law.default_shape());
}

std::vector<Parameter> parameter_defaults(const std::string& model, Dimension dimension) {
  const detail::Law& law = detail::law_of(model);
  std::vector<Parameter> list;
  if (law.uses_c_star) list.push_back({"c_star", law.default_c_star});
  if (law.uses_A) list.push_back({"A", einstein_coefficient(dimension)});
  for (const detail::ShapeParameter& p : law.shape) list.push_back({p.name, p.default_value});
  return list;
}

std::unique_ptr<Closure> make(const std::string& model, const std::vector<Parameter>& parameters,
                              Dimension dimension) {
  const detail::Law& law = detail::law_of(model);
  std::vector<Parameter> values = parameter_defaults(model, dimension);
  for (const Parameter& given : parameters) {
    auto it = std::find_if(values.begin(), values.end(),
                           [&](const Parameter& p) { return p.name == given.name; });
    if (it == values.end()) {
      std::string allowed;
      for (const Parameter& p : values) allowed += (allowed.empty() ? "" : ", ") + p.name;
      throw InputError("<arguments>", given.name, detail::format_number(given.value),
                       allowed.empty() ? "no parameters (model " + model + " has none)"
                                       : "a parameter of " + model + ": " + allowed,
                       "is not a parameter of this model");
    }
    it->value = given.value;
  }
  double c_star = 0.0, A = 0.0;
  detail::ShapeValues shape{};
  for (const Parameter& p : values) {
    if (std::isnan(p.value) && p.name == "c_star") {
      throw InputError("<arguments>", "c_star", "<absent>", "(0, inf), finite",
                       "is required for model " + model + " (it has no default)");
    }
    check_parameter(p.name, p.value);
    if (p.name == "c_star") {
      c_star = p.value;
    } else if (p.name == "A") {
      A = p.value;
    } else {
      for (std::size_t i = 0; i < law.shape.size(); ++i) {
        if (p.name == law.shape[i].name) shape[i] = p.value;
      }
    }
  }
  return std::make_unique<AnalyticClosure>(law, c_star, A, shape);
}

Dimension model_dimension(const std::string& model) {
  if (model == "tabulated") return Dimension::two;
  return detail::law_of(model).dimension;
}

ValidRange valid_range(const Closure& closure) {
  return {0.0, closure.critical_concentration()};
}

std::string to_string(ConcentrationAxis axis) {
  return axis == ConcentrationAxis::effective ? "effective" : "nominal";
}

LawDerivatives law_derivatives(const std::string& model, double c, double c_star, double A) {
  const detail::Law& law = detail::law_of(model);
  if (law.uses_c_star) check_parameter("c_star", c_star);
  if (law.uses_A) check_parameter("A", A);
  if (!std::isfinite(c) || c < 0.0 || (law.uses_c_star && c >= c_star)) {
    throw DomainError("law '" + model + "': c = " + detail::format_number(c) +
                      " is outside [0, c*) = [0, " +
                      detail::format_number(law.uses_c_star ? c_star : infinity) + ")");
  }
  const LawDerivatives d = law.evaluate(c, c_star, A, law.default_shape());
  if (!std::isfinite(d.value) || !std::isfinite(d.d_c) || !std::isfinite(d.d_c_star) ||
      !std::isfinite(d.d_A)) {
    throw DomainError("law '" + model + "': at c = " + detail::format_number(c) +
                      " mu_r or a derivative overflows double precision");
  }
  return d;
}

}  // namespace suspension::closure
