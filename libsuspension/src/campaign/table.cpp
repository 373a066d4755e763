// Per-method, per-concentration statistics and the closure fits (table.hpp).
#include <suspension/campaign/table.hpp>
#include <suspension/core/error.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace suspension::campaign {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// A run enters the table only when accepted (record.hpp: finished, steady state reliable,
// window >= min_window tau_int); the others are counted per c.
bool usable(const RunRecord& r) {
  return r.status == "finished" && r.accepted && std::isfinite(r.viscosity) && r.viscosity > 0 && std::isfinite(r.viscosity_stderr) &&
         r.viscosity_stderr >= 0;
}

ConcentrationRow make_row(double c, const std::vector<std::size_t>& runs, const std::vector<RunRecord>& records) {
  ConcentrationRow row;
  row.concentration = c;
  row.runs = runs;
  std::vector<double> values, errors;
  double profile_sum = 0, profile_err2 = 0;
  std::size_t profile_count = 0;
  double reynolds = 0, temperature = 0;
  for (auto i : runs) {
    const auto& r = records[i];
    values.push_back(r.viscosity);
    errors.push_back(r.viscosity_stderr);
    if (std::isfinite(r.viscosity_profile) && std::isfinite(r.viscosity_profile_stderr)) {
      profile_sum += r.viscosity_profile;
      profile_err2 += r.viscosity_profile_stderr * r.viscosity_profile_stderr;
      ++profile_count;
    }
    reynolds += r.reynolds;
    temperature += r.temperature;
    row.cpu_seconds += r.cpu_seconds();
  }
  row.mu_s = analysis::ensemble_statistics(values, errors);
  row.accepted = runs.size();
  double half = 0, half_err2 = 0, ceff = 0, ceff_err2 = 0;
  std::size_t halves = 0, ceffs = 0;
  for (auto i : runs) {
    const auto& r = records[i];
    if (std::isfinite(r.first_half) && std::isfinite(r.second_half) && std::isfinite(r.half_stderr)) {
      half += (r.second_half - r.first_half) / r.viscosity;
      half_err2 += 2.0 * r.half_stderr * r.half_stderr / (r.viscosity * r.viscosity);
      ++halves;
    }
    if (std::isfinite(r.effective_concentration)) {
      ceff += r.effective_concentration;
      if (std::isfinite(r.effective_concentration_stderr)) {
        ceff_err2 += r.effective_concentration_stderr * r.effective_concentration_stderr;
      }
      ++ceffs;
    }
  }
  row.half_difference = halves ? half / static_cast<double>(halves) : nan;
  row.half_difference_stderr = halves ? std::sqrt(half_err2) / static_cast<double>(halves) : nan;
  row.effective_concentration = ceffs ? ceff / static_cast<double>(ceffs) : nan;
  row.effective_concentration_stderr = ceffs ? std::sqrt(ceff_err2) / static_cast<double>(ceffs) : nan;
  // Where the discs are: <w> over the runs that recorded it.
  std::vector<double> weights, weight_errors;
  for (auto i : runs) {
    const auto& r = records[i];
    if (std::isfinite(r.shear_weight)) {
      weights.push_back(r.shear_weight);
      weight_errors.push_back(std::isfinite(r.shear_weight_stderr) ? r.shear_weight_stderr : 0.0);
    }
  }
  row.shear_weight_runs = weights.size();
  row.shear_weight = row.shear_weight_stderr = row.einstein_mu_r = nan;
  if (!weights.empty()) {
    const auto w = analysis::ensemble_statistics(weights, weight_errors);
    row.shear_weight = w.mean;
    row.shear_weight_stderr =
        weights.size() == 1 ? w.within_run_error : std::max(w.standard_error, w.within_run_error);
    // as the run's /result/einstein_mu_r: NaN where c_eff was not measured (no bulk fluid)
    row.einstein_mu_r = 1.0 + 2.0 * row.effective_concentration * row.shear_weight;
  }
  const double n = static_cast<double>(runs.size());
  row.reynolds = reynolds / n;
  row.temperature = temperature / n;
  if (profile_count > 0) {
    const double m = static_cast<double>(profile_count);
    row.mu_s_profile = profile_sum / m;
    row.mu_s_profile_stderr = std::sqrt(profile_err2) / m;
  } else {
    row.mu_s_profile = row.mu_s_profile_stderr = nan;
  }
  // One realization: no spread measured; the error of the mean is the run's own. Several: the
  // scatter of the realizations, but never less than the within-run errors combined. With the
  // 2-5 realizations of a campaign the sample standard deviation is a poor estimate (for n = 2
  // its 95% interval spans 0.45x to 32x the true one), and two runs that agree by chance
  // would otherwise carry a weight in the fits that their own errors do not support.
  if (row.mu_s.count == 1) {
    row.mu_s.standard_error = row.mu_s.within_run_error;
  } else if (std::isfinite(row.mu_s.within_run_error)) {
    row.mu_s.standard_error = std::max(row.mu_s.standard_error, row.mu_s.within_run_error);
  }
  return row;
}

// mu_r of a row against mu0 (the c = 0 row of the same method), errors propagated.
void normalise(ConcentrationRow& row, const ConcentrationRow* zero) {
  if (!zero) {
    row.mu_r = row.mu_r_std = row.mu_r_stderr = row.mu_r_within_run = row.mu_r_placement = nan;
    return;
  }
  const double mu0 = zero->mu_s.mean;
  const double rel0 = zero->mu_s.standard_error / mu0;
  row.mu_r = row.mu_s.mean / mu0;
  row.mu_r_std = row.mu_s.standard_deviation / mu0;
  if (&row == zero) {
    row.mu_r = 1.0;  // the normalisation point: exact by definition
    row.mu_r_stderr = 0.0;
    row.mu_r_within_run = row.mu_r_placement = 0.0;
    row.syst_definition = row.syst_window = row.syst_total = row.syst_total_eq5 = 0.0;
    return;
  }
  const double mu_r_profile = row.mu_s_profile / zero->mu_s_profile;
  row.syst_definition = std::isfinite(mu_r_profile) ? std::abs(mu_r_profile - row.mu_r) : nan;
  row.syst_window = std::isfinite(row.half_difference) ? 0.5 * row.mu_r * std::abs(row.half_difference) : nan;
  row.syst_total_eq5 = std::isfinite(row.syst_window) ? row.syst_window : 0.0;
  row.syst_total = std::hypot(std::isfinite(row.syst_definition) ? row.syst_definition : 0.0,
                              std::isfinite(row.syst_window) ? row.syst_window : 0.0);
  const double rel = row.mu_s.standard_error / row.mu_s.mean;
  row.mu_r_stderr = row.mu_r * std::sqrt(rel * rel + rel0 * rel0);
  row.mu_r_within_run = row.mu_r * row.mu_s.within_run_error / row.mu_s.mean;
  row.mu_r_placement = row.mu_r * row.mu_s.placement_error / row.mu_s.mean;
}


FitSet fit_set(const std::string& name, closure::FitData data, const FitSettings& settings) {
  FitSet set;
  set.name = name;
  set.data = std::move(data);
  if (set.data.c.size() < 2) {
    set.problem = "too few points with an error (" + std::to_string(set.data.c.size()) +
                  "; the fits need at least 2 concentrations c > 0 with mu_r measured)";
    return set;
  }
  // Each model on its own: one that cannot be fitted (a note in `problem`) does not
  // take the others with it. Ranked like closure::fit_models.
  const auto options = fit_options(settings);
  for (const auto& model : settings.models) {
    try {
      set.fits.push_back(closure::fit_model(model, set.data, options));
    } catch (const Error& e) {
      set.problem += (set.problem.empty() ? "" : "; ") + model + ": " + e.what();
    }
  }
  // AICc is undefined (infinite) for a model with n <= k + 1 points: with so few points
  // it would rank the parameter-free Einstein law first whatever its chi2. Rank by AIC then.
  auto criterion = options.criterion;
  for (const auto& fit : set.fits) {
    if (!std::isfinite(closure::criterion_value(fit.statistics, criterion)) &&
        std::isfinite(closure::criterion_value(fit.statistics, closure::Criterion::aic))) {
      criterion = closure::Criterion::aic;
    }
  }
  if (criterion != options.criterion) {
    set.problem += std::string(set.problem.empty() ? "" : "; ") + "ranked by aic, not " + settings.criterion +
                   " (undefined with " + std::to_string(set.data.c.size()) + " points for some models)";
  }
  std::stable_sort(set.fits.begin(), set.fits.end(), [&](const closure::ModelFit& a, const closure::ModelFit& b) {
    return closure::criterion_value(a.statistics, criterion) < closure::criterion_value(b.statistics, criterion);
  });
  for (std::size_t i = 0; i < set.fits.size(); ++i) {
    set.fits[i].statistics.rank = static_cast<int>(i + 1);
    set.fits[i].statistics.criterion = closure::to_string(criterion);
  }
  return set;
}

}  // namespace

closure::FitOptions fit_options(const FitSettings& s) {
  closure::FitOptions o;
  o.dimension = closure::Dimension::two;  // the channel is 2D: A = 2 (eq. 1)
  o.bootstrap_samples = s.bootstrap_samples;
  o.scale_errors = s.scale_errors;
  o.seed = s.seed;
  o.criterion = closure::criterion_from_string(s.criterion);
  return o;
}

closure::FitData MethodTable::fit_data(double max_concentration, const std::string& shifted_by) const {
  closure::FitData d;
  d.source = method;
  for (const auto& row : rows) {
    if (row.concentration <= 0 || row.concentration > max_concentration) continue;
    if (!std::isfinite(row.mu_r) || !std::isfinite(row.mu_r_stderr) || !(row.mu_r_stderr > 0)) continue;
    if (!std::isfinite(row.axis_c) || !(row.axis_c > 0)) continue;
    const double x_error = std::isfinite(row.mu_r_slope) && std::isfinite(row.axis_c_stderr)
                               ? row.mu_r_slope * row.axis_c_stderr
                               : 0.0;
    d.c.push_back(row.axis_c);
    const double shift = shifted_by.empty() ? 0.0 : row.systematic(shifted_by);
    d.mu_r.push_back(row.mu_r + (std::isfinite(shift) ? shift : 0.0));
    d.sigma.push_back(std::hypot(row.mu_r_stderr, x_error));
  }
  return d;
}

const FitSet* CampaignTable::best_set() const {
  for (const auto& s : fit_sets) {
    if (s.name == closure_from) return s.fits.empty() ? nullptr : &s;
  }
  if (closure_from != "all") return nullptr;
  for (const auto& s : fit_sets) {  // one method: its own set is "all" of it
    if (!s.fits.empty()) return &s;
  }
  return nullptr;
}

CampaignTable build_table(const CampaignScene& scene, const std::vector<RunRecord>& records,
                          std::size_t runs_planned) {
  CampaignTable table;
  table.runs_planned = runs_planned;
  table.closure_from = scene.fit.closure_from;
  for (const auto& r : records) {
    if (!r.borrowed_from.empty()) continue;  // the lender's runs (mu0_from): not this campaign's count or CPU
    if (r.status == "finished") {
      ++table.runs_finished;
      table.cpu_seconds += r.cpu_seconds();
    } else if (r.status == "failed") {
      ++table.runs_failed;
    }
  }
  for (const auto& method : scene.methods) {
    MethodTable mt;
    mt.method = method;
    // mu0 from another campaign (mu0_from.hpp): its c = 0 records stand for this campaign's own,
    // but only all of them: while one is not finished, none enters (mu0 and every mu_r NaN), not
    // a mean of fewer runs than this campaign would have averaged.
    mt.mu0_from = scene.mu0_from;
    std::string missing;
    for (const auto& r : records) {
      if (r.group == method && !r.borrowed_from.empty() && r.status != "finished") {
        missing += std::string(missing.empty() ? "" : "; ") + "r" + std::to_string(r.realization) +
                   " not finished (" + r.message + ")";
      }
    }
    if (!missing.empty()) mt.mu0_problem = "mu0 from " + scene.mu0_from + ": " + missing;
    const auto counted = [&](const RunRecord& r) {
      return r.group == method && (r.borrowed_from.empty() || mt.mu0_problem.empty());
    };
    std::map<double, std::vector<std::size_t>> by_c;
    for (std::size_t i = 0; i < records.size(); ++i) {
      if (counted(records[i]) && usable(records[i])) by_c[records[i].concentration].push_back(i);
    }
    std::map<double, std::size_t> finished_at;
    for (const auto& r : records) {
      if (counted(r) && r.status == "finished") ++finished_at[r.concentration];
    }
    for (const auto& [c, runs] : by_c) {
      auto ordered = runs;  // realization order: the statistics do not depend on finishing order
      std::sort(ordered.begin(), ordered.end(),
                [&](std::size_t a, std::size_t b) { return records[a].realization < records[b].realization; });
      mt.rows.push_back(make_row(c, ordered, records));
      mt.rows.back().finished = finished_at[c];
    }
    std::vector<std::pair<double, std::size_t>> none;
    for (const auto& [c, count] : finished_at) {
      if (!by_c.count(c)) none.emplace_back(c, count);
    }
    table.rejected.emplace_back(method, std::move(none));
    const ConcentrationRow* zero = !mt.rows.empty() && mt.rows.front().concentration == 0 ? &mt.rows.front() : nullptr;
    for (auto& row : mt.rows) normalise(row, zero);
    mt.mu0 = zero ? zero->mu_s.mean : nan;
    mt.mu0_stderr = zero ? zero->mu_s.standard_error : nan;
    table.methods.push_back(std::move(mt));
  }
  table.concentration_axis = scene.fit.concentration_axis;
  fill_axis_and_internal_systematics(scene, table);
  apply_comparisons(scene, table);
  if (table.methods.size() > 1) {
    closure::FitData all;
    all.source = scene.name + " (all methods)";
    for (const auto& mt : table.methods) {
      const auto d = mt.fit_data(scene.fit.max_concentration);
      all.c.insert(all.c.end(), d.c.begin(), d.c.end());
      all.mu_r.insert(all.mu_r.end(), d.mu_r.begin(), d.mu_r.end());
      all.sigma.insert(all.sigma.end(), d.sigma.begin(), d.sigma.end());
    }
    table.fit_sets.push_back(fit_set("all", std::move(all), scene.fit));
  }
  for (const auto& mt : table.methods) {
    auto d = mt.fit_data(scene.fit.max_concentration);
    d.source = scene.name + " (" + mt.method + ")";
    table.fit_sets.push_back(fit_set(mt.method, std::move(d), scene.fit));
  }
  fit_parameter_systematics(scene, table);
  return table;
}

}  // namespace suspension::campaign
