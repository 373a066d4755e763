// The Python module `suspension` (pybind11) over the C++ closure API (suspension/closure.hpp,
// suspension/fit.hpp). See libsuspension/src/closure/README.md, "Python".
//
//   import suspension, numpy as np
//   law = suspension.Closure("maron-pierce", c_star=0.77)
//   mu_r, dmu_r_dc = law.eval(0.3)                  # 2.68402, 11.4214
//   mu_r, dmu_r_dc = law.eval(np.linspace(0, 0.6, 7))
//   law = suspension.Closure.open("tables/production-closure.yaml")
//   fits = suspension.fit(c, mu_r, sigma, models=["maron-pierce", "mooney"])
//
// Every suspension::Error becomes a ValueError carrying the library's message (file, key,
// value, allowed range). An array with a bad entry raises ValueError naming its index and
// value; nothing is returned then.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <suspension/closure.hpp>
#include <suspension/fit.hpp>
#include <suspension/version.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;
namespace sc = suspension::closure;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

sc::Dimension dimension_of(int d) {
  if (d == 2) return sc::Dimension::two;
  if (d == 3) return sc::Dimension::three;
  throw suspension::InputError("<arguments>", "dimension", std::to_string(d), "2 | 3",
                               "is not a dimension");
}

// A closure with what a closure file says about it (mu0, dimension, valid range, fit,
// provenance); a closure made by name has the defaults of closure.hpp.
struct PyClosure {
  sc::ClosureFile file;

  const sc::Closure& law() const { return *file.closure; }

  py::object eval(const py::object& c) const {
    if (py::isinstance<py::float_>(c) || py::isinstance<py::int_>(c)) {
      const sc::Value v = law().evaluate(c.cast<double>());
      return py::make_tuple(v.relative_viscosity, v.derivative);
    }
    auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(c);
    if (!array) {
      throw py::type_error("Closure.eval: c must be a float or an array of floats");
    }
    std::vector<py::ssize_t> shape(array.shape(), array.shape() + array.ndim());
    py::array_t<double> mu(shape), dmu(shape);
    const double* in = array.data();
    double* out_mu = mu.mutable_data();
    double* out_dmu = dmu.mutable_data();
    const py::ssize_t n = array.size();
    for (py::ssize_t i = 0; i < n; ++i) {
      try {
        const sc::Value v = law().evaluate(in[i]);
        out_mu[i] = v.relative_viscosity;
        out_dmu[i] = v.derivative;
      } catch (const suspension::Error& e) {
        // Name the entry by its (multi-)index, as numpy would print it.
        std::string index;
        py::ssize_t rest = i;
        std::vector<py::ssize_t> digits(shape.size());
        for (std::size_t d = shape.size(); d-- > 0;) {
          digits[d] = rest % shape[d];
          rest /= shape[d];
        }
        for (std::size_t d = 0; d < digits.size(); ++d) {
          index += (d ? ", " : "") + std::to_string(digits[d]);
        }
        throw py::value_error("c[" + index + "] = " + py::repr(py::float_(in[i])).cast<std::string>() +
                              ": " + e.what());
      }
    }
    return py::make_tuple(mu, dmu);
  }
};

py::dict fit_statistics(const sc::FitStatistics& s) {
  py::dict parameters, stderr_, systematic, ci;
  for (std::size_t j = 0; j < s.parameter_names.size(); ++j) {
    const std::string& name = s.parameter_names[j];
    parameters[py::str(name)] = s.parameter_values[j];
    stderr_[py::str(name)] = j < s.parameter_stderr.size() ? s.parameter_stderr[j] : nan;
    systematic[py::str(name)] = j < s.parameter_systematic.size() ? s.parameter_systematic[j] : nan;
    ci[py::str(name)] = py::make_tuple(j < s.ci_low.size() ? s.ci_low[j] : nan,
                                       j < s.ci_high.size() ? s.ci_high[j] : nan);
  }
  py::dict d;
  d["points"] = s.points;
  d["dof"] = s.dof;
  d["chi2"] = s.chi2;
  d["chi2_per_dof"] = s.chi2_per_dof;
  d["aic"] = s.aic;
  d["aicc"] = s.aicc;
  d["bic"] = s.bic;
  d["criterion"] = s.criterion;
  d["rank"] = s.rank;
  d["parameters"] = parameters;
  d["stderr"] = stderr_;
  d["systematic"] = systematic;
  d["ci"] = ci;
  d["confidence"] = s.confidence;
  d["bootstrap_samples"] = s.bootstrap_samples;
  d["errors_scaled"] = s.errors_scaled;
  d["covariance"] = s.covariance;
  return d;
}

}  // namespace

PYBIND11_MODULE(_suspension, m) {
  m.doc() = "Slurry viscosity closures mu_s(c) = mu0 mu_r(c) of the suspension library "
            "(C++ closure API; see libsuspension/src/closure/README.md)";
  m.attr("__version__") = suspension::version;

  // One exception family in C++, ValueError in Python (the library's message unchanged).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const suspension::Error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  m.def("models", &sc::analytic_models,
        "The model names Closure() accepts (analytic laws; 'tabulated' comes from files)");

  py::class_<PyClosure>(m, "Closure",
                        "A viscosity closure: mu_r(c) and dmu_r/dc, immutable except regularize()")
      .def(py::init([](const std::string& model, std::optional<double> c_star,
                       std::optional<double> A, std::optional<double> mu1,
                       std::optional<double> mu2, std::optional<double> I0,
                       std::optional<int> dimension) {
             const sc::Dimension d = dimension ? dimension_of(*dimension) : sc::model_dimension(model);
             std::vector<sc::Parameter> given;
             const auto add = [&](const char* name, const std::optional<double>& value) {
               if (value) given.push_back({name, *value});
             };
             // c_star and A are ignored by a law without them, as by the C and C++ make();
             // boyer's constants given to another law are errors (ValueError).
             bool has_c_star = false, has_A = false;
             for (const sc::Parameter& p : sc::parameter_defaults(model, d)) {
               has_c_star = has_c_star || p.name == "c_star";
               has_A = has_A || p.name == "A";
             }
             if (has_c_star) add("c_star", c_star);
             if (has_A) add("A", A);
             add("mu1", mu1);
             add("mu2", mu2);
             add("I0", I0);
             PyClosure closure;
             closure.file.closure = sc::make(model, given, d);
             closure.file.dimension = d;
             closure.file.mu0_units = "1";
             return closure;
           }),
           py::arg("model"), py::arg("c_star") = py::none(), py::arg("A") = py::none(),
           py::arg("mu1") = py::none(), py::arg("mu2") = py::none(), py::arg("I0") = py::none(),
           py::arg("dimension") = py::none(),
           "A closure by model name (suspension.models()). c_star and A are ignored by a law "
           "without them (as in the C API); mu1, mu2, I0 are boyer's. Parameters not given take their "
           "defaults: A the dimension's Einstein coefficient (2 in 2D, 2.5 in 3D), c_star "
           "0.62 (zarraga) or 0.585 (boyer), boyer's mu1 0.32, mu2 0.7, I0 0.005; c_star of "
           "mooney, maron-pierce, krieger-dougherty, eilers is required. dimension: 2 or 3 "
           "(default: 3 for thomas, zarraga, boyer, else 2).")
      .def_static("open",
                  [](const std::string& path) {
                    PyClosure closure;
                    closure.file = sc::load(path);
                    return closure;
                  },
                  py::arg("path"), "Read a closure file (YAML)")
      .def("eval", &PyClosure::eval, py::arg("c"),
           "(mu_r, dmu_r_dc) at c: floats for a float, arrays of c's shape for an array. "
           "c < 0, NaN, inf, or c >= c* without a regularisation raise ValueError (for an "
           "array: naming the first bad entry's index and value).")
      .def("regularize",
           [](PyClosure& self, double c_cap) -> PyClosure& {
             self.file.closure = self.law().regularized(c_cap);
             return self;
           },
           py::arg("c_cap"), py::return_value_policy::reference_internal,
           "Continue the law past c_cap (0 < c_cap < c*) by its tangent line (C1, finite, "
           "increasing). Changes this closure (as the C API does) and returns it.")
      .def_property_readonly("model", [](const PyClosure& self) { return self.law().model(); })
      .def_property_readonly("c_star",
                             [](const PyClosure& self) { return self.law().critical_concentration(); },
                             "c* (inf for einstein and thomas; a table's last c)")
      .def_property_readonly("c_cap",
                             [](const PyClosure& self) {
                               const auto& r = self.law().regularization();
                               return r ? r->c_cap : std::numeric_limits<double>::infinity();
                             })
      .def_property_readonly("parameters",
                             [](const PyClosure& self) {
                               py::dict d;
                               for (const sc::Parameter& p : self.law().parameters()) {
                                 d[py::str(p.name)] = p.value;
                               }
                               return d;
                             })
      .def_property_readonly("dimension",
                             [](const PyClosure& self) { return static_cast<int>(self.file.dimension); },
                             "2 (c an area fraction of discs) or 3 (a volume fraction of spheres)")
      .def_property_readonly("valid_range",
                             [](const PyClosure& self) {
                               const sc::ValidRange r = sc::valid_range(self.file);
                               return py::make_tuple(r.lo, r.hi);
                             },
                             "(lo, hi): where the closure holds; a file's valid_range, else "
                             "the law's domain [0, c*)")
      .def_property_readonly("concentration_axis",
                             [](const PyClosure& self) { return sc::to_string(self.file.concentration_axis); })
      .def_property_readonly("mu0", [](const PyClosure& self) { return self.file.mu0; })
      .def_property_readonly("mu0_units", [](const PyClosure& self) { return self.file.mu0_units; })
      .def_property_readonly("fit",
                             [](const PyClosure& self) -> py::object {
                               if (!self.file.fit) return py::none();
                               return fit_statistics(*self.file.fit);
                             },
                             "The closure file's fit statistics (dict) or None")
      .def_property_readonly("provenance",
                             [](const PyClosure& self) {
                               py::dict d;
                               d["table"] = self.file.provenance.table;
                               d["commit"] = self.file.provenance.commit;
                               d["date"] = self.file.provenance.date;
                               d["notes"] = self.file.provenance.notes;
                               return d;
                             })
      .def("__repr__", [](const PyClosure& self) {
        std::string text = "suspension.Closure('" + self.law().model() + "'";
        for (const sc::Parameter& p : self.law().parameters()) {
          text += ", " + p.name + "=" + py::repr(py::float_(p.value)).cast<std::string>();
        }
        return text + ")";
      });

  m.def("fit",
        [](const std::vector<double>& c, const std::vector<double>& mu_r,
           const std::vector<double>& sigma, std::vector<std::string> models, int dimension,
           bool fit_A, int bootstrap, std::uint64_t seed, const std::string& criterion,
           bool scale_errors) {
          sc::FitData data{c, mu_r, sigma, "<python>"};
          sc::FitOptions options;
          options.dimension = dimension_of(dimension);
          options.fit_A = fit_A;
          options.bootstrap_samples = bootstrap;
          options.seed = seed;
          options.criterion = sc::criterion_from_string(criterion);
          options.scale_errors = scale_errors;
          std::vector<sc::ModelFit> fits = sc::fit_models(data, options, std::move(models));
          py::list out;
          for (sc::ModelFit& f : fits) {
            py::dict d = fit_statistics(f.statistics);
            d["model"] = f.model();
            d["converged"] = f.converged;
            d["at_bound"] = f.at_bound;
            PyClosure closure;
            closure.file.dimension = options.dimension;
            closure.file.fit = f.statistics;
            closure.file.closure = std::move(f.closure);
            d["closure"] = py::cast(std::move(closure));
            out.append(d);
          }
          return out;
        },
        py::arg("c"), py::arg("mu_r"), py::arg("sigma"),
        py::arg("models") = std::vector<std::string>{}, py::arg("dimension") = 2,
        py::arg("fit_A") = false, py::arg("bootstrap") = 1000,
        py::arg("seed") = std::uint64_t{20131010}, py::arg("criterion") = "aicc",
        py::arg("scale_errors") = false,
        "Weighted least-squares fits of the models (default: einstein, mooney, maron-pierce, "
        "krieger-dougherty, eilers) to mu_r +- sigma at c, ranked best first by the "
        "criterion, as `suspension closure fit`: a list of dicts with model, rank, "
        "parameters, stderr, ci, chi2, chi2_per_dof, aic, aicc, bic, ... and closure.");
}
