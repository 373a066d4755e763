// The concentration axis and the error budget of a campaign's table (budget.hpp).
#include <suspension/campaign/budget.hpp>
#include <suspension/campaign/table.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

namespace suspension::campaign {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string g(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Linear interpolation of y(x) over increasing x; outside: the end values (flat).
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty()) return nan;
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto hi = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  const std::size_t lo = hi - 1;
  const double t = (at - x[lo]) / (x[hi] - x[lo]);
  return y[lo] + t * (y[hi] - y[lo]);
}

// A table's usable points on the fit axis (c = 0 included as mu_r = 1): sorted by axis.
struct Curve {
  std::vector<double> axis, log_mu, rel_err;
};

Curve curve_of(const MethodTable& mt) {
  Curve k;
  for (const auto& r : mt.rows) {
    if (!std::isfinite(r.axis_c) || !std::isfinite(r.mu_r) || !(r.mu_r > 0)) continue;
    if (!k.axis.empty() && !(r.axis_c > k.axis.back())) continue;  // not monotone: leave out
    k.axis.push_back(r.axis_c);
    k.log_mu.push_back(std::log(r.mu_r));
    k.rel_err.push_back(std::isfinite(r.mu_r_stderr) ? r.mu_r_stderr / r.mu_r : 0.0);
  }
  return k;
}

void recompute_total(ConcentrationRow& row) {
  double sum2 = 0, sum2_eq5 = 0;
  for (const auto& s : row.systematics) {
    if (!std::isfinite(s.shift)) continue;
    sum2 += s.shift * s.shift;
    if (s.kind != "definition") sum2_eq5 += s.shift * s.shift;
  }
  row.syst_total = row.concentration > 0 ? std::sqrt(sum2) : 0.0;
  row.syst_total_eq5 = row.concentration > 0 ? std::sqrt(sum2_eq5) : 0.0;
}

std::vector<double> read_or_empty(const h5::File& f, const std::string& path) {
  return f.exists(path) ? f.read_doubles(path) : std::vector<double>{};
}

Comparison compare(const CampaignScene& scene, const MethodTable& mine, const std::string& kind,
                   const std::string& campaign, bool in_budget, bool effective) {
  Comparison out;
  out.kind = kind;
  out.campaign = campaign;
  out.method = mine.method;
  out.in_budget = in_budget;
  const auto path = scene.output_directory / (campaign + ".h5");
  if (!std::filesystem::exists(path)) {
    out.problem = "not measured yet (" + path.string() + " does not exist)";
    return out;
  }
  try {
    const auto f = h5::File::open_read(path);
    const std::string t = "/methods/" + mine.method + "/table";
    if (!f.exists(t + "/c")) {
      out.problem = path.string() + " has no table of method " + mine.method;
      return out;
    }
    const auto c = f.read_doubles(t + "/c");
    const auto mu_r = f.read_doubles(t + "/mu_r");
    const auto mu_r_stderr = f.read_doubles(t + "/mu_r_stderr");
    auto c_eff = read_or_empty(f, t + "/c_eff");
    auto c_eff_stderr = read_or_empty(f, t + "/c_eff_stderr");
    if (c_eff.size() != c.size()) c_eff.assign(c.size(), nan);
    if (c_eff_stderr.size() != c.size()) c_eff_stderr.assign(c.size(), nan);
    const auto axis = concentration_axis_values(c, c_eff, c_eff_stderr, effective);
    const Curve here = curve_of(mine);
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (!(c[i] > 0) || !std::isfinite(axis.value[i]) || !std::isfinite(mu_r[i]) || !(mu_r[i] > 0)) continue;
      if (here.axis.size() < 2 || axis.value[i] < here.axis.front() || axis.value[i] > here.axis.back()) continue;
      const double mine_mu = std::exp(interpolate(here.axis, here.log_mu, axis.value[i]));
      const double mine_rel = interpolate(here.axis, here.rel_err, axis.value[i]);
      const double other_rel = std::isfinite(mu_r_stderr[i]) ? mu_r_stderr[i] / mu_r[i] : 0.0;
      out.c.push_back(c[i]);
      out.axis.push_back(axis.value[i]);
      out.mu_r.push_back(mu_r[i]);
      out.mu_r_stderr.push_back(mu_r_stderr[i]);
      out.ratio_minus_one.push_back(mu_r[i] / mine_mu - 1.0);
      out.ratio_stderr.push_back(mu_r[i] / mine_mu * std::hypot(mine_rel, other_rel));
    }
    if (out.c.empty()) out.problem = "no concentration of " + campaign + " lies inside this table's span";
  } catch (const Error& e) {
    out.problem = std::string("could not read ") + path.string() + ": " + e.what();
  }
  return out;
}

}  // namespace

AxisValues concentration_axis_values(const std::vector<double>& c, const std::vector<double>& c_eff,
                                     const std::vector<double>& c_eff_stderr, bool effective) {
  AxisValues a;
  const std::size_t n = c.size();
  a.value.assign(n, nan);
  a.stderr_.assign(n, 0.0);
  a.note.assign(n, "");
  for (std::size_t i = 0; i < n; ++i) {
    if (!effective || c[i] <= 0) {
      a.value[i] = c[i];
      continue;
    }
    if (std::isfinite(c_eff[i]) && c_eff[i] > 0) {
      a.value[i] = c_eff[i];
      a.stderr_[i] = std::isfinite(c_eff_stderr[i]) ? c_eff_stderr[i] : 0.0;
      continue;
    }
    // No measured c_eff: the ratio of the nearest row below with one, else the nearest above.
    std::size_t from = n;
    for (std::size_t j = i; j-- > 0;) {
      if (c[j] > 0 && std::isfinite(c_eff[j]) && c_eff[j] > 0) {
        from = j;
        break;
      }
    }
    for (std::size_t j = i + 1; from == n && j < n; ++j) {
      if (c[j] > 0 && std::isfinite(c_eff[j]) && c_eff[j] > 0) from = j;
    }
    if (from == n) {
      a.note[i] = "no c_eff measured at any c";
      continue;
    }
    const double ratio = c_eff[from] / c[from];
    a.value[i] = c[i] * ratio;
    a.stderr_[i] = std::isfinite(c_eff_stderr[from]) ? c[i] * c_eff_stderr[from] / c[from] : 0.0;
    a.note[i] = "c_eff = c x " + g(ratio) + ", the ratio measured at c = " + g(c[from]) +
                " (no bulk fluid to measure R_h against at this c)";
  }
  return a;
}

void fill_axis_and_internal_systematics(const CampaignScene& scene, CampaignTable& table) {
  // Effective only when every method measured c_eff somewhere (synthetic tables and runs too
  // short for the density estimator have none): one axis for every fit set, else nominal.
  bool effective = scene.fit.concentration_axis == "effective";
  for (const auto& mt : table.methods) {
    bool any = false;
    for (const auto& r : mt.rows) any = any || (r.concentration > 0 && std::isfinite(r.effective_concentration) &&
                                                r.effective_concentration > 0);
    const bool discs = std::any_of(mt.rows.begin(), mt.rows.end(), [](const auto& r) { return r.concentration > 0; });
    if (discs && !any) effective = false;
  }
  table.concentration_axis = effective ? "effective" : "nominal";
  if (effective != (scene.fit.concentration_axis == "effective")) {
    table.axis_note = "fit.concentration_axis is effective, but no c_eff was measured in every method: the fits use the nominal c";
  }
  for (auto& mt : table.methods) {
    std::vector<double> c, ce, ces;
    for (const auto& r : mt.rows) {
      c.push_back(r.concentration);
      ce.push_back(r.effective_concentration);
      ces.push_back(r.effective_concentration_stderr);
    }
    const auto axis = concentration_axis_values(c, ce, ces, effective);
    for (std::size_t i = 0; i < mt.rows.size(); ++i) {
      auto& r = mt.rows[i];
      r.axis_c = axis.value[i];
      r.axis_c_stderr = axis.stderr_[i];
      r.axis_note = axis.note[i];
    }
    // Slopes d mu_r / d axis from the neighbouring rows (one-sided at the ends).
    for (std::size_t i = 0; i < mt.rows.size(); ++i) {
      const std::size_t lo = i > 0 ? i - 1 : i, hi = i + 1 < mt.rows.size() ? i + 1 : i;
      const auto& a = mt.rows[lo];
      const auto& b = mt.rows[hi];
      const double dx = b.axis_c - a.axis_c;
      mt.rows[i].mu_r_slope = hi > lo && dx > 0 ? (b.mu_r - a.mu_r) / dx : nan;
    }
    for (auto& r : mt.rows) {
      r.systematics.clear();
      if (!(r.concentration > 0)) continue;
      const double mu_r_profile_shift = std::isfinite(r.syst_definition) ? r.syst_definition : nan;
      // signed: the profile estimate minus eq. (5) (normalise() stored the magnitude)
      double definition = nan;
      if (std::isfinite(mu_r_profile_shift) && mt.rows.front().concentration == 0) {
        definition = r.mu_s_profile / mt.rows.front().mu_s_profile - r.mu_r;
      }
      r.systematics.push_back({"definition", definition, nan});
      r.systematics.push_back({"window", std::isfinite(r.half_difference) ? 0.5 * r.mu_r * r.half_difference : nan,
                               std::isfinite(r.half_difference_stderr) ? 0.5 * r.mu_r * r.half_difference_stderr : nan});
      recompute_total(r);
    }
  }
}

void apply_comparisons(const CampaignScene& scene, CampaignTable& table) {
  table.comparisons.clear();
  for (auto& mt : table.methods) {
    for (const auto* list : {&scene.fit.systematics, &scene.fit.comparisons}) {
      const bool in_budget = list == &scene.fit.systematics;
      for (const auto& [kind, campaigns] : *list) {
        for (const auto& name : campaigns) {
          table.comparisons.push_back(compare(scene, mt, kind, name, in_budget, table.concentration_axis == "effective"));
        }
        if (!in_budget) continue;
        // The kind's relative shift at each row: per campaign interpolated through (0, 0),
        // flat beyond its last point; the largest |shift| over the campaigns of the kind.
        for (auto& r : mt.rows) {
          if (!(r.concentration > 0)) continue;
          double best = nan, best_err = nan;
          for (std::size_t k = table.comparisons.size() - campaigns.size(); k < table.comparisons.size(); ++k) {
            const auto& cmp = table.comparisons[k];
            if (cmp.c.empty() || !std::isfinite(r.axis_c)) continue;
            std::vector<double> x = {0.0}, y = {0.0}, e = {0.0};
            for (std::size_t j = 0; j < cmp.axis.size(); ++j) {
              if (cmp.axis[j] <= x.back()) continue;
              x.push_back(cmp.axis[j]);
              y.push_back(cmp.ratio_minus_one[j]);
              e.push_back(cmp.ratio_stderr[j]);
            }
            const double rel = interpolate(x, y, r.axis_c);
            if (!std::isfinite(best) || std::abs(rel) > std::abs(best)) {
              best = rel;
              best_err = interpolate(x, e, r.axis_c);
            }
          }
          r.systematics.push_back({kind, std::isfinite(best) ? best * r.mu_r : nan,
                                   std::isfinite(best_err) ? best_err * r.mu_r : nan});
          recompute_total(r);
        }
      }
    }
  }
}

std::vector<std::string> systematic_kinds(const CampaignScene& scene) {
  std::vector<std::string> kinds = {"definition", "window"};
  for (const auto& [kind, list] : scene.fit.systematics) kinds.push_back(kind);
  return kinds;
}

void fit_parameter_systematics(const CampaignScene& scene, CampaignTable& table) {
  const auto kinds = systematic_kinds(scene);
  auto options = fit_options(scene.fit);
  options.bootstrap_samples = 0;
  for (auto& set : table.fit_sets) {
    for (auto& fit : set.fits) {
      auto& s = fit.statistics;
      std::vector<double> sum2(s.parameter_values.size(), 0.0);
      for (const auto& kind : kinds) {
        closure::FitData shifted;
        for (const auto& mt : table.methods) {
          if (set.name != "all" && mt.method != set.name) continue;
          const auto d = mt.fit_data(scene.fit.max_concentration, kind);
          shifted.c.insert(shifted.c.end(), d.c.begin(), d.c.end());
          shifted.mu_r.insert(shifted.mu_r.end(), d.mu_r.begin(), d.mu_r.end());
          shifted.sigma.insert(shifted.sigma.end(), d.sigma.begin(), d.sigma.end());
        }
        if (shifted.c.size() != set.data.c.size()) continue;
        try {
          const auto refit = closure::fit_model(fit.model(), shifted, options);
          for (std::size_t j = 0; j < sum2.size() && j < refit.statistics.parameter_values.size(); ++j) {
            const double d = refit.statistics.parameter_values[j] - s.parameter_values[j];
            if (std::isfinite(d)) sum2[j] += d * d;
          }
        } catch (const Error&) {
          // a shifted set that cannot be fitted leaves that kind out of the parameter budget
        }
      }
      s.parameter_systematic.assign(sum2.size(), 0.0);
      for (std::size_t j = 0; j < sum2.size(); ++j) s.parameter_systematic[j] = std::sqrt(sum2[j]);
    }
  }
}

namespace {
std::string how_measured(const std::string& kind, const CampaignScene& scene) {
  if (kind == "definition") return "mu_r from the profile curvature minus mu_r from eq. (5), the same windows";
  if (kind == "window") return "mu_r (mu_2nd half - mu_1st half) / (2 mu_s), mean over the accepted runs";
  std::string names;
  for (const auto& [k, list] : scene.fit.systematics) {
    if (k != kind) continue;
    for (const auto& n : list) names += (names.empty() ? "" : ", ") + n;
  }
  return "mu_r of campaign(s) " + names + " against this one's at the same " + scene.fit.concentration_axis +
         " concentration, relative difference interpolated through 0 at c = 0 (campaign/budget.hpp)";
}
}  // namespace

void write_budget(h5::File& f, const CampaignScene& scene, const CampaignTable& table) {
  const auto kinds = systematic_kinds(scene);
  for (const auto& mt : table.methods) {
    const std::string t = "/methods/" + mt.method + "/table";
    std::vector<double> x, xe;
    std::vector<std::string> notes;
    for (const auto& r : mt.rows) {
      x.push_back(r.axis_c);
      xe.push_back(r.axis_c_stderr);
    }
    f.write(t + "/c_fit", x, "1 (the fits' concentration: " + table.concentration_axis + ")");
    f.write(t + "/c_fit_stderr", xe, "1");
    std::string note_text;
    for (const auto& r : mt.rows) {
      if (!r.axis_note.empty()) note_text += "c = " + g(r.concentration) + ": " + r.axis_note + "\n";
    }
    f.set_attribute(t + "/c_fit", "notes", note_text);
    f.set_attribute(t + "/c_fit", "concentration_axis", table.concentration_axis);
    for (const auto& kind : kinds) {
      std::vector<double> v, e;
      for (const auto& r : mt.rows) {
        double shift = r.concentration > 0 ? nan : 0.0, err = nan;
        for (const auto& s : r.systematics) {
          if (s.kind == kind) {
            shift = s.shift;
            err = s.stderr_;
          }
        }
        v.push_back(shift);
        e.push_back(err);
      }
      f.write(t + "/syst_" + kind, v, "1 (signed shift of mu_r)");
      f.set_attribute(t + "/syst_" + kind, "how_measured", how_measured(kind, scene));
      f.write(t + "/syst_" + kind + "_stderr", e, "1 (of the shift; NaN: not known)");
    }
  }
  for (const auto& cmp : table.comparisons) {
    const std::string g0 = "/comparisons/" + cmp.kind + "/" + cmp.campaign + "/" + cmp.method;
    f.create_group(g0);
    f.set_attribute(g0, "in_budget", static_cast<std::int64_t>(cmp.in_budget ? 1 : 0));
    f.set_attribute(g0, "problem", cmp.problem);
    f.write(g0 + "/c", cmp.c, "1 (nominal, of the other campaign)");
    f.write(g0 + "/c_fit", cmp.axis, "1 (" + table.concentration_axis + ")");
    f.write(g0 + "/mu_r", cmp.mu_r, "1");
    f.write(g0 + "/mu_r_stderr", cmp.mu_r_stderr, "1");
    f.write(g0 + "/ratio_minus_one", cmp.ratio_minus_one, "1 (mu_r,other / mu_r,this at c_fit - 1)");
    f.write(g0 + "/ratio_stderr", cmp.ratio_stderr, "1");
  }
}

std::string budget_report(const CampaignTable& table) {
  std::ostringstream out;
  char line[256];
  if (!table.axis_note.empty()) out << "\nnote: " << table.axis_note << "\n";
  for (const auto& mt : table.methods) {
    if (mt.rows.empty()) continue;
    out << "\nerror budget of " << mt.method << " (relative to mu_r; c_fit: " << table.concentration_axis << ")\n";
    out << "  " << std::string(6, ' ') << "c" << "   c_fit    stat";
    for (const auto& s : mt.rows.back().systematics) {
      std::snprintf(line, sizeof line, " %10.10s", s.kind.c_str());
      out << line;
    }
    out << "      total   eq5 total\n";
    for (const auto& r : mt.rows) {
      if (!(r.concentration > 0)) continue;
      std::snprintf(line, sizeof line, "  %7.3f %7.4f %7.4f", r.concentration, r.axis_c, r.mu_r_stderr / r.mu_r);
      out << line;
      for (const auto& s : r.systematics) {
        std::snprintf(line, sizeof line, " %+10.4f", s.shift / r.mu_r);
        out << line;
      }
      std::snprintf(line, sizeof line, " %10.4f %11.4f\n", std::hypot(r.mu_r_stderr, r.syst_total) / r.mu_r,
                    std::hypot(r.mu_r_stderr, r.syst_total_eq5) / r.mu_r);
      out << line;
      if (!r.axis_note.empty()) out << "          (" << r.axis_note << ")\n";
    }
  }
  for (const auto& cmp : table.comparisons) {
    out << "\n" << (cmp.in_budget ? "systematic " : "comparison ") << cmp.kind << ": " << cmp.campaign << " ("
        << cmp.method << ") against this table\n";
    if (!cmp.problem.empty()) out << "  " << cmp.problem << "\n";
    for (std::size_t i = 0; i < cmp.c.size(); ++i) {
      std::snprintf(line, sizeof line, "  c = %.3f (c_fit %.4f): mu_r %.4g +- %.3g, ratio - 1 = %+.4f +- %.4f (%.1f sigma)\n",
                    cmp.c[i], cmp.axis[i], cmp.mu_r[i], cmp.mu_r_stderr[i], cmp.ratio_minus_one[i], cmp.ratio_stderr[i],
                    cmp.ratio_stderr[i] > 0 ? std::abs(cmp.ratio_minus_one[i]) / cmp.ratio_stderr[i] : 0.0);
      out << line;
    }
  }
  return out.str();
}

}  // namespace suspension::campaign
