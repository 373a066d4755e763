// The error budget (campaign/budget.hpp): the effective concentration axis, the systematics
// measured by comparison with another campaign, and their propagation into the fitted
// parameters and the closure file. Synthetic tables drawn from known laws, so every expected
// number is known in advance.
#include <suspension/campaign/budget.hpp>
#include <suspension/campaign/scene.hpp>
#include <suspension/campaign/table.hpp>
#include <suspension/closure.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/temp_dir.hpp"

namespace {

using namespace suspension;

// Runs of a Maron-Pierce suspension whose law holds on the effective axis c_eff = k c:
// mu_r = MP(k c; c* = 0.77), 1% noise, c_eff measured with stderr 0.002 (NaN at c >= nan_from).
std::vector<campaign::RunRecord> effective_records(double k, double scale, double nan_from, unsigned seed) {
  const auto law = closure::make("maron-pierce", 0.77, 2.0);
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<campaign::RunRecord> out;
  for (int i = 0; i <= 10; ++i) {
    const double c = 0.05 * i;
    for (int r = 1; r <= 4; ++r) {
      campaign::RunRecord x;
      x.group = x.method = "pd";
      x.concentration = c;
      x.realization = r;
      x.status = "finished";
      x.accepted = true;
      const double mu_r = c > 0 ? scale * law->relative_viscosity(k * c) : 1.0;
      x.viscosity = 0.8 * mu_r * (1 + 0.01 * normal(engine));
      x.viscosity_stderr = 0.008 * mu_r;
      x.viscosity_profile = x.viscosity;
      x.viscosity_profile_stderr = x.viscosity_stderr;
      x.first_half = x.second_half = x.viscosity;
      x.half_stderr = x.viscosity_stderr;
      x.effective_concentration = c >= nan_from ? std::nan("") : k * c;
      x.effective_concentration_stderr = c >= nan_from ? std::nan("") : 0.002;
      if (c == 0) x.effective_concentration = x.effective_concentration_stderr = 0;
      x.wall_seconds = 1;
      x.threads = 1;
      out.push_back(x);
    }
  }
  return out;
}

campaign::CampaignScene scene_named(const std::string& name, const std::filesystem::path& dir) {
  campaign::CampaignScene s;
  s.name = name;
  s.file = name + ".yaml";
  s.methods = {"pd"};
  s.fluid_particles = 10000;
  s.realizations = 4;
  for (int i = 0; i <= 10; ++i) s.concentrations.push_back(0.05 * i);
  s.fit.bootstrap_samples = 0;
  s.fit.models = {"maron-pierce", "mooney"};
  s.output_directory = dir;
  return s;
}

const closure::ModelFit& fit_of(const campaign::CampaignTable& t, const std::string& model) {
  for (const auto& f : t.best_set()->fits) {
    if (f.model() == model) return f;
  }
  throw std::runtime_error("no fit " + model);
}

TEST(ConcentrationAxis, MeasuredScaledFromBelowOrAboveAndNominal) {
  const std::vector<double> c = {0, 0.1, 0.2, 0.3}, ce = {0, std::nan(""), 0.24, std::nan("")},
                            cs = {0, std::nan(""), 0.004, std::nan("")};
  const auto a = campaign::concentration_axis_values(c, ce, cs, true);
  EXPECT_EQ(a.value[0], 0.0);
  EXPECT_DOUBLE_EQ(a.value[1], 0.1 * 1.2);    // nothing below: the ratio from above
  EXPECT_DOUBLE_EQ(a.value[2], 0.24);         // measured
  EXPECT_DOUBLE_EQ(a.value[3], 0.3 * 1.2);    // the ratio from below
  EXPECT_DOUBLE_EQ(a.stderr_[3], 0.3 * 0.004 / 0.2);  // the same relative error
  EXPECT_TRUE(a.note[2].empty());
  EXPECT_NE(a.note[3].find("c = 0.2"), std::string::npos) << a.note[3];
  const auto n = campaign::concentration_axis_values(c, ce, cs, false);
  EXPECT_EQ(n.value, c);
}

// A law that holds against c_eff = 1.2 c is recovered on the effective axis (c* = 0.77) and
// not on the nominal one (c* = 0.77 / 1.2); the closure file says which axis, and its valid
// range is the span of the fitted c_eff.
TEST(ErrorBudget, TheEffectiveAxisRecoversTheLawAndTheFileSaysSo) {
  test_support::TempDir dir("budget-axis");
  auto scene = scene_named("axis", dir.path());
  const auto records = effective_records(1.2, 1.0, 0.4, 7);  // no c_eff at 0.4-0.5: scaled
  const auto table = campaign::build_table(scene, records, records.size());
  EXPECT_EQ(table.concentration_axis, "effective");
  const auto& mp = fit_of(table, "maron-pierce");
  // 1% noise on 40 runs: c* to a few 1e-3; 0.01 is > 5 standard errors.
  EXPECT_NEAR(mp.statistics.parameter_values[0], 0.77, 0.01);
  scene.fit.concentration_axis = "nominal";
  const auto nominal = campaign::build_table(scene, records, records.size());
  EXPECT_NEAR(fit_of(nominal, "maron-pierce").statistics.parameter_values[0], 0.77 / 1.2, 0.01);

  scene.fit.concentration_axis = "effective";
  const auto path = dir.path() / "axis-closure.yaml";
  campaign::write_closure_file(scene, table, path);
  const auto file = closure::load(path);
  EXPECT_EQ(file.concentration_axis, closure::ConcentrationAxis::effective);
  ASSERT_TRUE(file.valid_range.has_value());
  EXPECT_NEAR(file.valid_range->lo, 0.06, 1e-12);       // 1.2 x 0.05
  EXPECT_NEAR(file.valid_range->hi, 0.6, 1e-12);        // 1.2 x 0.5, scaled from c = 0.35's ratio
  // The in-campaign systematics are zero by construction (profile = eq. 5, equal halves).
  for (const auto& row : table.methods[0].rows) EXPECT_NEAR(row.syst_total, 0.0, 1e-12) << row.concentration;
}

// A comparison campaign whose mu_r is 4% higher at every c (a resolution effect, say) gives a
// systematic of 4% of mu_r at the compared points, interpolated through 0 at c = 0, and a
// parameter systematic equal to the c* change of the law refitted 4% higher.
TEST(ErrorBudget, AComparisonCampaignBecomesASystematicOfTheRowsAndTheParameters) {
  test_support::TempDir dir("budget-compare");
  // The other campaign: mu_r x 1.04, compared at c = 0.1, 0.3, 0.5 only.
  auto other_scene = scene_named("other", dir.path());
  auto other = effective_records(1.2, 1.04, 1.0, 11);
  std::erase_if(other, [](const campaign::RunRecord& r) {
    const int k = static_cast<int>(std::lround(r.concentration * 20));
    return k != 0 && k != 2 && k != 6 && k != 10;
  });
  const auto other_table = campaign::build_table(other_scene, other, other.size());
  campaign::write_campaign_file(other_scene, other, other_table, true, dir.path() / "other.h5");

  auto scene = scene_named("main", dir.path());
  scene.fit.systematics = {{"resolution", {"other"}}};
  scene.fit.comparisons = {{"lattice", {"missing-campaign"}}};
  const auto records = effective_records(1.2, 1.0, 1.0, 7);
  const auto table = campaign::build_table(scene, records, records.size());
  ASSERT_EQ(table.comparisons.size(), 2u);
  const auto& cmp = table.comparisons[0];
  EXPECT_TRUE(cmp.problem.empty()) << cmp.problem;
  ASSERT_EQ(cmp.c.size(), 3u);
  for (std::size_t i = 0; i < cmp.c.size(); ++i) {
    // the two tables' noise (1% per run, 4 runs, both sides, interpolation): within 4 sigma
    EXPECT_NEAR(cmp.ratio_minus_one[i], 0.04, 4 * cmp.ratio_stderr[i] + 1e-3) << cmp.c[i];
    EXPECT_GT(cmp.ratio_stderr[i], 0.003);
    EXPECT_LT(cmp.ratio_stderr[i], 0.02);
  }
  EXPECT_NE(table.comparisons[1].problem.find("not measured yet"), std::string::npos);
  for (const auto& row : table.methods[0].rows) {
    if (row.concentration == 0) continue;
    const double rel = row.systematic("resolution") / row.mu_r;
    if (row.concentration >= 0.1 - 1e-9) {
      EXPECT_NEAR(rel, 0.04, 0.015) << row.concentration;
    } else {  // c = 0.05: half way between 0 (c = 0) and the value at c = 0.1
      EXPECT_NEAR(rel, 0.5 * table.methods[0].rows[2].systematic("resolution") / table.methods[0].rows[2].mu_r,
                  0.003);
    }
    EXPECT_NEAR(row.syst_total, std::abs(row.systematic("resolution")), 1e-12);
    // no definition shift in these rows: eq. (5)'s own total is the same
    EXPECT_NEAR(row.syst_total_eq5, row.syst_total, 1e-12);
  }
  // The parameter systematic: the refit of the data shifted by each row's systematic.
  const auto& mp = fit_of(table, "maron-pierce");
  ASSERT_EQ(mp.statistics.parameter_systematic.size(), 1u);
  const double c_star = mp.statistics.parameter_values[0];
  // mu_r x 1.04 at all c moves the Maron-Pierce c* by about -0.004 .. -0.01 here (dominated
  // by the dilute points); the propagated systematic must be of that size and far above zero.
  EXPECT_GT(mp.statistics.parameter_systematic[0], 1e-3);
  EXPECT_LT(mp.statistics.parameter_systematic[0], 0.03);
  EXPECT_NEAR(c_star, 0.77, 0.01);
  RecordProperty("c_star_systematic", std::to_string(mp.statistics.parameter_systematic[0]));

  // Products: the columns and datasets exist with the kind's name.
  const auto csv = campaign::table_csv(scene, table);
  EXPECT_NE(csv.find("syst_resolution,syst_total,c_fit,c_fit_stderr"), std::string::npos);
  campaign::write_campaign_file(scene, records, table, true, dir.path() / "main.h5");
  const auto f = h5::File::open_read(dir.path() / "main.h5");
  EXPECT_TRUE(f.exists("/methods/pd/table/syst_resolution"));
  EXPECT_TRUE(f.exists("/methods/pd/table/syst_total_eq5"));
  EXPECT_TRUE(f.exists("/comparisons/resolution/other/pd/ratio_minus_one"));
  EXPECT_TRUE(f.has_attribute("/fits/pd/maron-pierce", "c_star_systematic"));
  campaign::write_closure_file(scene, table, dir.path() / "main-closure.yaml");
  const auto file = closure::load(dir.path() / "main-closure.yaml");
  ASSERT_TRUE(file.fit.has_value());
  ASSERT_EQ(file.fit->parameter_systematic.size(), 1u);
  EXPECT_NEAR(file.fit->parameter_systematic[0], mp.statistics.parameter_systematic[0], 1e-9);
}

TEST(ErrorBudget, SceneKeysAreCheckedWithClearErrors) {
  const std::string base = "name: t\nfluid_particles: 100\nfit:\n";
  const auto s = campaign::read_campaign_scene(
      base + "  concentration_axis: nominal\n  systematics: {resolution: [a, b], shear_rate: c}\n", "t.yaml", {});
  EXPECT_EQ(s.fit.concentration_axis, "nominal");
  ASSERT_EQ(s.fit.systematics.size(), 2u);
  EXPECT_EQ(s.fit.systematics[0].second, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(s.fit.systematics[1].second, (std::vector<std::string>{"c"}));
  for (const std::string bad : {"  concentration_axis: volume\n", "  systematics: [a]\n",
                                "  systematics: {window: [a]}\n", "  systematics: {resolution: [../x]}\n",
                                "  comparisons: {lattice: []}\n"}) {
    try {
      campaign::read_campaign_scene(base + bad, "t.yaml", {});
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("t.yaml"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("fit."), std::string::npos) << e.what();
    }
  }
}

}  // namespace
