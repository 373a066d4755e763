// The table from run records: per-c statistics against hand computation, mu_r with the
// error of mu0 propagated, the fits on a table drawn from Maron-Pierce, and the product
// files (NAME.h5 readable by the closure fitter, the closure file loadable, the CSV layout).
#include <suspension/campaign/record.hpp>
#include <suspension/campaign/scene.hpp>
#include <suspension/campaign/table.hpp>
#include <suspension/core/error.hpp>
#include <suspension/closure.hpp>
#include <suspension/io/atomic_file.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/fit.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "support/temp_dir.hpp"

namespace {

using namespace suspension;

campaign::RunRecord record(const std::string& method, double c, int r, double mu, double se) {
  campaign::RunRecord x;
  x.group = x.method = method;
  x.concentration = c;
  x.realization = r;
  x.status = "finished";
  x.accepted = true;  // steady and a long enough window (judge_run; tested below)
  x.viscosity = mu;
  x.viscosity_stderr = se;
  x.viscosity_profile = mu * 1.01;
  x.viscosity_profile_stderr = 2 * se;
  x.wall_seconds = 10;
  x.threads = 2;
  x.file = method + "-c" + std::to_string(c) + "-r" + std::to_string(r) + ".h5";
  return x;
}

campaign::CampaignScene scene_for(const std::vector<std::string>& methods, std::vector<double> c, int n) {
  campaign::CampaignScene s;
  s.name = "synthetic";
  s.file = "synthetic.yaml";
  s.methods = methods;
  s.fluid_particles = 4900;
  s.concentrations = std::move(c);
  s.realizations = n;
  s.fit.bootstrap_samples = 200;
  return s;
}

TEST(CampaignTable, StatisticsMatchHandComputation) {
  const auto scene = scene_for({"pd"}, {0.0, 0.3}, 3);
  std::vector<campaign::RunRecord> records = {
      record("pd", 0.0, 1, 1.00, 0.010), record("pd", 0.0, 2, 1.03, 0.012), record("pd", 0.0, 3, 0.97, 0.011),
      record("pd", 0.3, 1, 2.60, 0.030), record("pd", 0.3, 2, 2.80, 0.020), record("pd", 0.3, 3, 2.70, 0.025)};
  const auto table = campaign::build_table(scene, records, 6);
  ASSERT_EQ(table.methods.size(), 1u);
  const auto& rows = table.methods[0].rows;
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(table.runs_finished, 6u);
  EXPECT_NEAR(table.cpu_seconds, 6 * 20.0, 1e-12);  // wall x threads

  // c = 0: mean 1, std 0.03, stderr 0.03/sqrt(3)
  EXPECT_NEAR(rows[0].mu_s.mean, 1.0, 1e-14);
  EXPECT_NEAR(rows[0].mu_s.standard_deviation, 0.03, 1e-14);
  EXPECT_NEAR(rows[0].mu_s.standard_error, 0.03 / std::sqrt(3.0), 1e-14);
  EXPECT_DOUBLE_EQ(rows[0].mu_r, 1.0);
  EXPECT_DOUBLE_EQ(rows[0].mu_r_stderr, 0.0);
  // within-run part: sqrt(sum se^2)/n; placement spread: sqrt(s^2 - mean se^2)
  const double w0 = std::sqrt(0.01 * 0.01 + 0.012 * 0.012 + 0.011 * 0.011) / 3;
  EXPECT_NEAR(rows[0].mu_s.within_run_error, w0, 1e-14);
  const double mean_se2 = (0.01 * 0.01 + 0.012 * 0.012 + 0.011 * 0.011) / 3;
  EXPECT_NEAR(rows[0].mu_s.placement_spread, std::sqrt(0.03 * 0.03 - mean_se2), 1e-12);

  // c = 0.3: mean 2.7, std 0.1; mu_r = 2.7 with the relative errors in quadrature.
  EXPECT_NEAR(rows[1].mu_s.mean, 2.7, 1e-14);
  EXPECT_NEAR(rows[1].mu_s.standard_deviation, 0.1, 1e-13);
  EXPECT_NEAR(rows[1].mu_r, 2.7, 1e-13);
  EXPECT_NEAR(rows[1].mu_r_std, 0.1, 1e-13);
  const double rel = (0.1 / std::sqrt(3.0)) / 2.7, rel0 = 0.03 / std::sqrt(3.0);
  EXPECT_NEAR(rows[1].mu_r_stderr, 2.7 * std::sqrt(rel * rel + rel0 * rel0), 1e-13);
  EXPECT_NEAR(rows[1].mu_s_profile, 2.7 * 1.01, 1e-13);
}

TEST(CampaignTable, OneRealizationUsesTheRunsOwnError) {
  const auto scene = scene_for({"pd"}, {0.0, 0.2}, 1);
  const std::vector<campaign::RunRecord> records = {record("pd", 0.0, 1, 1.0, 0.02), record("pd", 0.2, 1, 1.8, 0.03)};
  const auto table = campaign::build_table(scene, records, 2);
  const auto& rows = table.methods[0].rows;
  EXPECT_TRUE(std::isnan(rows[1].mu_s.standard_deviation));
  EXPECT_NEAR(rows[1].mu_s.standard_error, 0.03, 1e-15);
  EXPECT_NEAR(rows[1].mu_r_stderr, 1.8 * std::hypot(0.03 / 1.8, 0.02), 1e-14);
}

TEST(CampaignTable, TheErrorOfTheMeanIsNeverBelowTheWithinRunErrors) {
  // Two placements that agree by chance (1.800 and 1.801) with within-run errors of 0.05:
  // their scatter (std 7e-4) would claim a 0.04% error of the mean; the within-run errors
  // combined, sqrt(2 x 0.05^2)/2 = 0.0354, are what the mean carries at least.
  const auto scene = scene_for({"pd"}, {0.0, 0.2}, 2);
  const std::vector<campaign::RunRecord> records = {record("pd", 0.0, 1, 1.0, 0.001), record("pd", 0.0, 2, 1.0, 0.001),
                                                    record("pd", 0.2, 1, 1.800, 0.05), record("pd", 0.2, 2, 1.801, 0.05)};
  const auto table = campaign::build_table(scene, records, 4);
  const auto& row = table.methods[0].rows[1];
  EXPECT_NEAR(row.mu_s.standard_deviation, 0.001 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(row.mu_s.standard_error, std::sqrt(2 * 0.05 * 0.05) / 2, 1e-12);
  // c = 0: both runs 1.0, within-run 0.001 each: the floor 7.1e-4 applies there too.
  EXPECT_NEAR(table.methods[0].rows[0].mu_s.standard_error, std::sqrt(2 * 0.001 * 0.001) / 2, 1e-12);
}

TEST(CampaignTable, FailedAndUnusableRunsAreCountedNotAveraged) {
  const auto scene = scene_for({"pd"}, {0.0, 0.2}, 2);
  auto bad = record("pd", 0.2, 2, std::nan(""), std::nan(""));
  auto failed = record("pd", 0.2, 1, 5.0, 0.1);
  failed.status = "failed";
  const std::vector<campaign::RunRecord> records = {record("pd", 0.0, 1, 1.0, 0.02), record("pd", 0.0, 2, 1.1, 0.02),
                                                    failed, bad};
  const auto table = campaign::build_table(scene, records, 4);
  EXPECT_EQ(table.runs_failed, 1u);
  EXPECT_EQ(table.runs_finished, 3u);
  ASSERT_EQ(table.methods[0].rows.size(), 1u);  // c = 0.2 has no usable run
}

// A two-method table drawn from Maron-Pierce c* = 0.77 with 2% noise per run.
std::vector<campaign::RunRecord> maron_pierce_records(const std::vector<std::string>& methods) {
  const auto law = closure::make("maron-pierce", 0.77, 2.0);
  std::mt19937_64 engine(42);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<campaign::RunRecord> records;
  for (const auto& m : methods) {
    const double mu0 = m == "pd" ? 0.8 : 1.3;  // each method has its own mu0
    for (int k = 0; k <= 12; ++k) {
      const double c = k * 0.05;
      for (int r = 1; r <= 5; ++r) {
        const double mu = mu0 * law->relative_viscosity(c) * (1 + 0.02 * normal(engine));
        records.push_back(record(m, c, r, mu, 0.01 * mu));
      }
    }
  }
  return records;
}

TEST(CampaignTable, FitsRecoverMaronPierceFromBothMethods) {
  auto c = campaign::default_concentrations();
  const auto scene = scene_for({"pd", "sph"}, c, 5);
  const auto records = maron_pierce_records(scene.methods);
  const auto table = campaign::build_table(scene, records, records.size());
  ASSERT_EQ(table.fit_sets.size(), 3u);
  EXPECT_EQ(table.fit_sets[0].name, "all");
  EXPECT_EQ(table.fit_sets[0].data.c.size(), 24u);  // 12 concentrations x 2 methods
  const auto* best = table.best_set();
  ASSERT_NE(best, nullptr);
  EXPECT_EQ(best->name, "all");
  ASSERT_FALSE(best->fits.empty());
  for (const auto& fit : best->fits) {
    if (fit.model() != "maron-pierce") continue;
    const double c_star = fit.statistics.parameter_values[0], se = fit.statistics.parameter_stderr[0];
    // 2% noise on 120 runs: c* within 4 standard errors of the truth (and within 0.02).
    EXPECT_NEAR(c_star, 0.77, std::max(4 * se, 1e-3));
    EXPECT_NEAR(c_star, 0.77, 0.02);
    EXPECT_EQ(fit.statistics.rank, 1) << "Maron-Pierce data should rank Maron-Pierce first";
  }
}

TEST(CampaignTable, FitMaxConcentrationLeavesTheTableWhole) {
  // fit.max_concentration: the fits see only c <= 0.5 (10 of 12 concentrations per method),
  // the table keeps every c.
  auto scene = scene_for({"pd", "sph"}, campaign::default_concentrations(), 5);
  scene.fit.max_concentration = 0.5;
  const auto records = maron_pierce_records(scene.methods);
  const auto table = campaign::build_table(scene, records, records.size());
  ASSERT_EQ(table.fit_sets.size(), 3u);
  EXPECT_EQ(table.fit_sets[0].data.c.size(), 20u);
  for (const auto& set : table.fit_sets) {
    for (double c : set.data.c) EXPECT_LE(c, 0.5);
  }
  EXPECT_EQ(table.methods[0].rows.size(), 13u);
}

TEST(CampaignTable, ClosureFromChoosesTheFitSetOfTheClosureFile) {
  // fit.closure_from: the closure file comes from the named set; its mu0 is that method's.
  // The PD data follow Maron-Pierce 0.77, the SPH data 1.3x higher (a method that disagrees):
  // the "all" fit lies between, the "pd" fit on the PD data.
  test_support::TempDir dir("closure-from");
  auto scene = scene_for({"pd", "sph"}, campaign::default_concentrations(), 5);
  scene.output_directory = dir.path();
  auto records = maron_pierce_records(scene.methods);
  for (auto& r : records) {
    if (r.method == "sph" && r.concentration > 0) r.viscosity *= 1.3;
  }
  const auto c_star_of = [](const campaign::FitSet& set) {
    for (const auto& fit : set.fits) {
      if (fit.model() == "maron-pierce") return fit.statistics.parameter_values[0];
    }
    return std::nan("");
  };
  scene.fit.closure_from = "pd";
  const auto table = campaign::build_table(scene, records, records.size());
  ASSERT_NE(table.best_set(), nullptr);
  EXPECT_EQ(table.best_set()->name, "pd");
  EXPECT_NEAR(c_star_of(*table.best_set()), 0.77, 0.02);
  EXPECT_LT(c_star_of(table.fit_sets[0]), 0.75);  // "all" is pulled down by the SPH points
  const auto p = campaign::products_of(scene);
  campaign::write_closure_file(scene, table, p.closure);
  const auto file = closure::load(p.closure);
  EXPECT_NEAR(file.mu0, 0.8, 0.05);  // PD's mu0
  EXPECT_NE(file.provenance.table.find("fit set 'pd'"), std::string::npos) << file.provenance.table;
  scene.fit.closure_from = "sph";
  const auto sph = campaign::build_table(scene, records, records.size());
  ASSERT_NE(sph.best_set(), nullptr);
  EXPECT_EQ(sph.best_set()->name, "sph");
  // The scene key: one of all and the campaign's methods.
  EXPECT_EQ(campaign::read_campaign_scene("methods: [pd, sph]\nfluid_particles: 900\nfit: {closure_from: sph}\n", "c.yaml").fit.closure_from,
            "sph");
  try {
    campaign::read_campaign_scene("methods: [pd]\nfluid_particles: 900\nfit: {closure_from: sph}\n", "c.yaml");
    ADD_FAILURE() << "closure_from: sph accepted in a PD-only campaign";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fit.closure_from"), std::string::npos) << e.what();
  }
}

TEST(CampaignTable, ProductsAreReadableByTheClosureLibrary) {
  test_support::TempDir dir("products");
  auto scene = scene_for({"pd", "sph"}, campaign::default_concentrations(), 5);
  scene.output_directory = dir.path();
  const auto records = maron_pierce_records(scene.methods);
  const auto table = campaign::build_table(scene, records, records.size());
  const auto p = campaign::products_of(scene);
  campaign::write_campaign_file(scene, records, table, true, p.h5);
  // /table of NAME.h5 is the fit input: the closure fitter reads it as it is.
  const auto data = closure::read_table(p.h5);
  ASSERT_EQ(data.c.size(), 25u);  // the normalisation point (0, 1, 0) and 24 points
  EXPECT_EQ(data.c[0], 0.0);
  EXPECT_EQ(data.sigma[0], 0.0);
  {
    const auto f = h5::File::open_read(p.h5);
    EXPECT_EQ(f.read_string("/status"), "complete");
    EXPECT_TRUE(f.exists("/methods/pd/table/mu_s_placement_spread"));
    EXPECT_TRUE(f.exists("/methods/sph/table/mu_r_stderr"));
    EXPECT_TRUE(f.exists("/fits/all/maron-pierce/curve_mu_r"));
    EXPECT_TRUE(f.exists("/fits/pd/mooney"));
    EXPECT_EQ(f.read_ints("/methods/pd/table/count").size(), 13u);
    EXPECT_NEAR(f.read_scalar("/compute/cpu_seconds"), 130 * 20.0, 1e-9);
    EXPECT_TRUE(f.has_attribute("/", "commit"));
    EXPECT_TRUE(f.has_attribute("/runs/pd-c0.300000-r2", "viscosity_units"));
  }
  campaign::write_closure_file(scene, table, p.closure);
  const auto file = closure::load(p.closure);
  EXPECT_EQ(file.closure->model(), table.best_set()->fits.front().model());
  ASSERT_TRUE(file.fit.has_value());
  EXPECT_EQ(file.fit->rank, 1);
  EXPECT_NEAR(file.mu0, 0.8, 0.05);  // the first method's (pd) mu0

  const std::string csv = campaign::table_csv(scene, table);
  std::istringstream lines(csv);
  std::string line;
  int data_rows = 0;
  bool header = false;
  while (std::getline(lines, line)) {
    if (line.rfind("#", 0) == 0) continue;
    if (!header) {
      EXPECT_EQ(line.rfind("c,method,count,mu_s,mu_s_std,mu_s_stderr,", 0), 0u) << line;
      header = true;
      continue;
    }
    ++data_rows;
  }
  EXPECT_EQ(data_rows, 26);  // 13 concentrations x 2 methods
  // The CSV is a table the closure fitter reads too (c, mu_r, mu_r_stderr by name).
  suspension::write_text_atomically(dir.path() / "t.csv", csv);
  const auto from_csv = closure::read_table(dir.path() / "t.csv");
  EXPECT_EQ(from_csv.c.size(), 26u);
}

// The dilute-limit check (run/disc_density.hpp): per row the mean shear weight <w> of the runs
// that recorded it, its error, and 1 + 2 c_eff <w>, by hand; runs without it (files of an older
// binary: NaN) are left out of <w> but not of mu_r; the CSV and the report carry them.
TEST(CampaignTable, ShearWeightAndTheEinsteinLimitByHand) {
  auto scene = scene_for({"pd"}, {0.0, 0.1}, 3);
  std::vector<campaign::RunRecord> records = {record("pd", 0.0, 1, 1.0, 0.01), record("pd", 0.0, 2, 1.0, 0.01),
                                              record("pd", 0.0, 3, 1.0, 0.01), record("pd", 0.1, 1, 1.20, 0.02),
                                              record("pd", 0.1, 2, 1.24, 0.02), record("pd", 0.1, 3, 1.22, 0.02)};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (auto& r : records) {
    r.shear_weight = r.shear_weight_stderr = nan;
    r.effective_concentration = r.concentration > 0 ? 0.12 : 0.0;
    r.effective_concentration_stderr = 0.0;
  }
  records[3].shear_weight = 0.6;
  records[3].shear_weight_stderr = 0.01;
  records[4].shear_weight = 0.8;
  records[4].shear_weight_stderr = 0.02;  // records[5]: an older file, NaN
  const auto table = campaign::build_table(scene, records, 6);
  const auto& row = table.methods[0].rows[1];
  EXPECT_EQ(row.accepted, 3u);
  EXPECT_NEAR(row.mu_s.mean, 1.22, 1e-14);  // all three runs in mu_r
  EXPECT_EQ(row.shear_weight_runs, 2u);
  EXPECT_NEAR(row.shear_weight, 0.7, 1e-14);
  // two runs: their std / sqrt(2) = 0.1, above the own errors combined sqrt(0.01^2 + 0.02^2) / 2
  EXPECT_NEAR(row.shear_weight_stderr, 0.1, 1e-14);
  EXPECT_NEAR(row.einstein_mu_r, 1.0 + 2.0 * 0.12 * 0.7, 1e-14);
  EXPECT_TRUE(std::isnan(table.methods[0].rows[0].shear_weight));  // c = 0: no discs
  const auto csv = campaign::table_csv(scene, table);
  EXPECT_NE(csv.find(",c_fit,c_fit_stderr,shear_weight,shear_weight_stderr,einstein_mu_r,syst_total_eq5\n"),
            std::string::npos);
  EXPECT_NE(csv.find(",0.7,0.1,1.168,0\n"), std::string::npos) << csv;
  const auto report = campaign::table_report(scene, table);
  EXPECT_NE(report.find("dilute limit: mu_r against 1 + 2 c_eff <w>"), std::string::npos) << report;
  EXPECT_NE(report.find("1.168"), std::string::npos) << report;
}

}  // namespace

// The hydrodynamic floor of tau_int (record.hpp): rho_s L^2 / (12 mu_s). A run whose own
// estimate is shorter gets the floor, its errors scaled by sqrt(floor / estimate) (the
// stderr of a mean grows as sqrt(tau_int)) and its effective samples by estimate / floor;
// a longer estimate is kept; a run without mu_s is left alone. Exact arithmetic: 1e-12.
TEST(CampaignTable, TheCorrelationTimeIsNeverBelowTheFluxModesFloor) {
  auto r = record("pd", 0.0, 1, 2.0, 0.02);
  r.density = 1.5;
  r.length = 40.0;
  r.correlation_time = 25.0;  // floor = 1.5 * 1600 / 24 = 100
  r.v_av_stderr = 0.003;
  r.effective_samples = 80.0;
  campaign::apply_hydrodynamic_floor(r);
  EXPECT_NEAR(r.correlation_time_hydrodynamic, 100.0, 1e-12);
  EXPECT_NEAR(r.correlation_time_estimate, 25.0, 1e-12);
  EXPECT_NEAR(r.correlation_time, 100.0, 1e-12);
  EXPECT_NEAR(r.error_scale, 2.0, 1e-12);
  EXPECT_NEAR(r.viscosity_stderr, 0.04, 1e-12);
  EXPECT_NEAR(r.v_av_stderr, 0.006, 1e-12);
  EXPECT_NEAR(r.effective_samples, 20.0, 1e-12);
  // The window is now counted in the floor's units: 2000 model time = 20 tau, not 80.
  r.steady = true;
  r.steady_start_time = 0;
  r.simulated_time = 2000;
  campaign::judge_run(r, 21);
  EXPECT_FALSE(r.accepted);
  EXPECT_NEAR(r.window_correlation_times, 20.0, 1e-12);

  auto longer = record("pd", 0.0, 1, 2.0, 0.02);
  longer.density = 1.5;
  longer.length = 40.0;
  longer.correlation_time = 150.0;
  campaign::apply_hydrodynamic_floor(longer);
  EXPECT_NEAR(longer.correlation_time, 150.0, 1e-12);
  EXPECT_NEAR(longer.error_scale, 1.0, 0.0);
  EXPECT_NEAR(longer.viscosity_stderr, 0.02, 1e-12);

  auto none = record("pd", 0.0, 1, std::numeric_limits<double>::quiet_NaN(), 0.02);
  none.correlation_time = 5.0;
  campaign::apply_hydrodynamic_floor(none);
  EXPECT_NEAR(none.correlation_time, 5.0, 0.0);
  EXPECT_TRUE(std::isnan(none.correlation_time_hydrodynamic));
}

// Acceptance (issue 12): a run enters the table only when its steady state is reliable and
// its window holds >= min_window tau_int of v_av; the others are counted (accepted of
// finished per c) and a c with none accepted is listed; continuation to max_steps.
TEST(CampaignTable, OnlyAcceptedRunsEnterAndTheOthersAreCounted) {
  auto judged = [](double window, bool steady) {
    auto r = record("pd", 0.1, 1, 2.0, 0.02);
    r.steady = steady;
    r.correlation_time = 10;
    r.steady_start_time = 100;
    r.simulated_time = 100 + window * 10;
    r.time_step = 0.01;
    r.steps = static_cast<std::int64_t>(r.simulated_time / r.time_step);
    campaign::judge_run(r, 20);
    return r;
  };
  const auto good = judged(25, true), short_window = judged(12, true), unsteady = judged(40, false);
  EXPECT_TRUE(good.accepted) << good.rejection;
  EXPECT_NEAR(good.window_correlation_times, 25, 1e-12);
  EXPECT_FALSE(short_window.accepted);
  EXPECT_NE(short_window.rejection.find("window 12.0 tau_int < 20"), std::string::npos) << short_window.rejection;
  EXPECT_FALSE(unsteady.accepted);
  EXPECT_NE(unsteady.rejection.find("steady state"), std::string::npos);
  // Continuation: the short run to t_steady + 1.25 x 20 tau = 350 model time = 35000 steps
  // (<= max_steps); the unsteady one to twice its steps; none past max_steps; none when accepted.
  EXPECT_EQ(campaign::continuation_steps(short_window, 1000000, 20), 35000);
  EXPECT_EQ(campaign::continuation_steps(unsteady, 1000000, 20), 2 * unsteady.steps);
  EXPECT_EQ(campaign::continuation_steps(short_window, 30000, 20), 30000);
  EXPECT_EQ(campaign::continuation_steps(short_window, short_window.steps, 20), 0);
  EXPECT_EQ(campaign::continuation_steps(good, 1000000, 20), 0);

  auto scene = scene_for({"pd"}, {0.0, 0.1, 0.2}, 2);
  std::vector<campaign::RunRecord> records{record("pd", 0.0, 1, 1.0, 0.01), record("pd", 0.0, 2, 1.02, 0.01), good,
                                           short_window, unsteady};
  records[2].realization = 1;
  records[3].realization = 2;
  records[4].concentration = 0.2;
  const auto table = campaign::build_table(scene, records, 6);
  ASSERT_EQ(table.methods.size(), 1u);
  const auto& rows = table.methods[0].rows;
  ASSERT_EQ(rows.size(), 2u);  // c = 0 and 0.1; c = 0.2 has no accepted run
  EXPECT_EQ(rows[1].accepted, 1u);
  EXPECT_EQ(rows[1].finished, 2u);
  EXPECT_EQ(rows[1].mu_s.count, 1u);
  const auto none = table.rejected_only("pd");
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0].first, 0.2);
  EXPECT_EQ(none[0].second, 1u);
  const auto csv = campaign::table_csv(scene, table);
  EXPECT_NE(csv.find("# pd c = 0.2: 0 of 1 finished runs accepted"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",c_eff,c_eff_stderr,accepted,finished,half_difference,half_difference_stderr"), std::string::npos);
}

// The error budget (issue 12): the definition systematic is |mu_r(profile) - mu_r(eq. 5)|
// with mu_r(profile) = mu_s_profile / mu0_profile, the window systematic mu_r |d| / 2 with d
// the mean relative first-to-second-half difference, the total their quadrature sum; all
// zero at c = 0 (the normalisation point); in the CSV as syst_* columns.
TEST(CampaignTable, ErrorBudgetFromTheDefinitionAndTheWindow) {
  auto scene = scene_for({"pd"}, {0.0, 0.2}, 1);
  auto zero = record("pd", 0.0, 1, 1.0, 0.01);
  zero.viscosity_profile = 1.02;  // mu0 from the profile 2% above eq. (5)
  auto run = record("pd", 0.2, 1, 2.0, 0.02);
  run.viscosity_profile = 2.0;    // mu_r(profile) = 2/1.02, mu_r(eq. 5) = 2
  run.first_half = 1.96;
  run.second_half = 2.04;         // d = 0.08 / 2 = 0.04
  run.half_stderr = 0.03;
  const auto table = campaign::build_table(scene, {zero, run}, 2);
  const auto& rows = table.methods[0].rows;
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].syst_total, 0.0);
  EXPECT_NEAR(rows[1].half_difference, 0.04, 1e-12);
  EXPECT_NEAR(rows[1].half_difference_stderr, std::sqrt(2.0) * 0.03 / 2.0, 1e-12);
  EXPECT_NEAR(rows[1].syst_definition, 2.0 - 2.0 / 1.02, 1e-12);
  EXPECT_NEAR(rows[1].syst_window, 0.5 * 2.0 * 0.04, 1e-12);
  EXPECT_NEAR(rows[1].syst_total, std::hypot(2.0 - 2.0 / 1.02, 0.04), 1e-12);
  // eq. (5)'s own budget leaves the definition kind out: here the window alone.
  EXPECT_EQ(rows[0].syst_total_eq5, 0.0);
  EXPECT_NEAR(rows[1].syst_total_eq5, 0.04, 1e-12);
  const auto csv = campaign::table_csv(scene, table);
  EXPECT_NE(csv.find(",syst_definition,syst_window,syst_total"), std::string::npos);
  EXPECT_NE(csv.find(",einstein_mu_r,syst_total_eq5\n"), std::string::npos);
}
