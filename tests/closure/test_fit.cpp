// The fits: exact recovery from noiseless data (with and without A), the analytic Jacobian
// behind them, deterministic bootstrap, statistics bookkeeping, ranking, error propagation,
// reading tables (CSV, HDF5) and bad data.
#include <gtest/gtest.h>
#include <suspension/closure.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/fit.hpp>

#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "synthetic.hpp"
#include "support/temp_dir.hpp"

namespace {

using namespace suspension::closure;
using suspension::closure::testing::grid;
using suspension::closure::testing::synthetic;
using TempDir = test_support::TempDir;

FitData noiseless(const Closure& law, const std::vector<double>& c) {
  FitData data;
  for (double x : c) {
    data.c.push_back(x);
    data.mu_r.push_back(law.relative_viscosity(x));
    data.sigma.push_back(0.02 * data.mu_r.back());
  }
  return data;
}

// Noiseless data: the fit returns the generating parameters to 1e-8 and chi2 ~ 0, from the
// automatic start (no initial guess), for every model.
TEST(ClosureFit, RecoversParametersFromNoiselessData) {
  const std::vector<std::pair<std::string, double>> truths{
      {"mooney", 0.99}, {"maron-pierce", 0.77}, {"krieger-dougherty", 0.67}, {"eilers", 0.6}};
  for (const auto& [model, c_star] : truths) {
    SCOPED_TRACE(model);
    const auto law = make(model, c_star, 2.0);
    FitOptions options;
    options.bootstrap_samples = 0;
    const ModelFit fit = fit_model(model, noiseless(*law, grid(0.05, 0.55)), options);
    EXPECT_TRUE(fit.converged);
    EXPECT_FALSE(fit.at_bound);
    EXPECT_EQ(fit.model(), model);
    EXPECT_NEAR(fit.closure->critical_concentration(), c_star, 1e-8);
    EXPECT_LT(fit.statistics.chi2, 1e-12);
    EXPECT_EQ(fit.statistics.parameter_names, std::vector<std::string>{"c_star"});
  }
}

TEST(ClosureFit, FitsAOnRequest) {
  const auto kd = make("krieger-dougherty", 0.67, 2.3);
  FitOptions options;
  options.fit_A = true;
  options.bootstrap_samples = 0;
  const ModelFit fit = fit_model("krieger-dougherty", noiseless(*kd, grid(0.05, 0.6)), options);
  ASSERT_EQ(fit.statistics.parameter_names, (std::vector<std::string>{"c_star", "A"}));
  EXPECT_NEAR(fit.statistics.parameter_values[0], 0.67, 1e-7);
  EXPECT_NEAR(fit.statistics.parameter_values[1], 2.3, 1e-6);
  EXPECT_NEAR(fit.closure->einstein_coefficient(), 2.3, 1e-6);
  EXPECT_EQ(fit.statistics.covariance.size(), 4u);
  EXPECT_EQ(fit.statistics.dof, 12 - 2);
  // Einstein: A alone (a linear fit), exact.
  const auto einstein = make("einstein", 0, 2.7);
  const ModelFit linear = fit_model("einstein", noiseless(*einstein, grid(0.05, 0.3)), options);
  ASSERT_EQ(linear.statistics.parameter_names, std::vector<std::string>{"A"});
  EXPECT_NEAR(linear.statistics.parameter_values[0], 2.7, 1e-9);
  // Einstein with A fixed has no parameter: chi2 is evaluated, nothing fitted.
  options.fit_A = false;
  const ModelFit fixed = fit_model("einstein", noiseless(*einstein, grid(0.05, 0.3)), options);
  EXPECT_TRUE(fixed.statistics.parameter_names.empty());
  EXPECT_EQ(fixed.statistics.dof, 6);
  EXPECT_GT(fixed.statistics.chi2, 1.0);  // A = 2 against data made with 2.7
}

// The statistics: chi2, dof, information criteria by their definitions, and the standard
// error from the covariance equals sqrt(1/sum(g_i^2/sigma_i^2)) for one parameter.
TEST(ClosureFit, StatisticsFollowTheirDefinitions) {
  std::mt19937_64 engine(7);
  const auto mp = make("maron-pierce", 0.77, 2.0);
  FitData data = synthetic(*mp, grid(0.05, 0.6), 0.04, engine);
  data.c.insert(data.c.begin(), 0.0);  // the normalisation point, skipped
  data.mu_r.insert(data.mu_r.begin(), 1.0);
  data.sigma.insert(data.sigma.begin(), 0.0);
  FitOptions options;
  options.bootstrap_samples = 0;
  const ModelFit fit = fit_model("maron-pierce", data, options);
  const FitStatistics& s = fit.statistics;
  const double c_star = s.parameter_values[0];
  double chi2 = 0, information = 0;
  for (std::size_t i = 1; i < data.c.size(); ++i) {
    const LawDerivatives d = law_derivatives("maron-pierce", data.c[i], c_star, 2.0);
    chi2 += std::pow((data.mu_r[i] - d.value) / data.sigma[i], 2);
    information += std::pow(d.d_c_star / data.sigma[i], 2);
  }
  EXPECT_EQ(s.points, 12);
  EXPECT_EQ(s.dof, 11);
  EXPECT_NEAR(s.chi2, chi2, 1e-12 * chi2);
  EXPECT_NEAR(s.chi2_per_dof, chi2 / 11, 1e-12);
  EXPECT_NEAR(s.aic, chi2 + 2, 1e-12);
  EXPECT_NEAR(s.aicc, chi2 + 2 + 4.0 / 10, 1e-12);
  EXPECT_NEAR(s.bic, chi2 + std::log(12.0), 1e-12);
  EXPECT_NEAR(s.parameter_stderr[0], 1 / std::sqrt(information), 1e-6 / std::sqrt(information));
  EXPECT_FALSE(s.errors_scaled);
  // At the minimum the gradient of chi2 vanishes: sum r_i g_i / sigma_i = 0.
  double gradient = 0;
  for (std::size_t i = 1; i < data.c.size(); ++i) {
    const LawDerivatives d = law_derivatives("maron-pierce", data.c[i], c_star, 2.0);
    gradient += (data.mu_r[i] - d.value) * d.d_c_star / (data.sigma[i] * data.sigma[i]);
  }
  EXPECT_LT(std::fabs(gradient), 1e-6 * std::sqrt(information));
  // Scaling: stderr multiplied by sqrt(chi2/dof).
  options.scale_errors = true;
  const ModelFit scaled = fit_model("maron-pierce", data, options);
  EXPECT_NEAR(scaled.statistics.parameter_stderr[0], s.parameter_stderr[0] * std::sqrt(s.chi2_per_dof), 1e-12);
  EXPECT_TRUE(scaled.statistics.errors_scaled);
}

TEST(ClosureFit, BootstrapIsDeterministicPerSeed) {
  std::mt19937_64 engine(11);
  const FitData data = synthetic(*make("maron-pierce", 0.77, 2.0), grid(0.05, 0.6), 0.04, engine);
  FitOptions options;
  options.bootstrap_samples = 300;
  options.seed = 5;
  const ModelFit a = fit_model("maron-pierce", data, options);
  const ModelFit b = fit_model("maron-pierce", data, options);
  EXPECT_EQ(a.statistics.ci_low, b.statistics.ci_low);
  EXPECT_EQ(a.statistics.ci_high, b.statistics.ci_high);
  EXPECT_EQ(a.statistics.bootstrap_samples, 300);
  EXPECT_EQ(a.bootstrap_failures, 0);
  options.seed = 6;
  const ModelFit c = fit_model("maron-pierce", data, options);
  EXPECT_NE(a.statistics.ci_low, c.statistics.ci_low);
  // The interval brackets the estimate, and its half-width is about 1.96 stderr (a nearly
  // linear problem: within 25 % with 300 samples).
  const FitStatistics& s = a.statistics;
  EXPECT_LT(s.ci_low[0], s.parameter_values[0]);
  EXPECT_GT(s.ci_high[0], s.parameter_values[0]);
  const double half = 0.5 * (s.ci_high[0] - s.ci_low[0]);
  EXPECT_NEAR(half / (1.96 * s.parameter_stderr[0]), 1.0, 0.25);
}

TEST(ClosureFit, RanksModelsBestFirst) {
  std::mt19937_64 engine(3);
  const FitData data = synthetic(*make("maron-pierce", 0.77, 2.0), grid(0.05, 0.6), 0.03, engine);
  FitOptions options;
  options.bootstrap_samples = 0;
  for (Criterion criterion : {Criterion::aicc, Criterion::aic, Criterion::bic}) {
    options.criterion = criterion;
    const std::vector<ModelFit> fits = fit_models(data, options);
    ASSERT_EQ(fits.size(), 5u);
    for (std::size_t i = 0; i < fits.size(); ++i) {
      EXPECT_EQ(fits[i].statistics.rank, static_cast<int>(i + 1));
      EXPECT_EQ(fits[i].statistics.criterion, to_string(criterion));
      if (i > 0) {
        EXPECT_LE(criterion_value(fits[i - 1].statistics, criterion),
                  criterion_value(fits[i].statistics, criterion));
      }
    }
    EXPECT_EQ(fits.front().model(), "maron-pierce");
  }
  const std::vector<ModelFit> two = fit_models(data, options, {"mooney", "krieger-dougherty"});
  EXPECT_EQ(two.size(), 2u);
  const std::string report = fit_report(fit_models(data, options), data, options);
  for (const std::string& model : default_fit_models()) {
    EXPECT_NE(report.find(model), std::string::npos) << report;
  }
  EXPECT_EQ(criterion_from_string("bic"), Criterion::bic);
  EXPECT_THROW(criterion_from_string("waic"), suspension::InputError);
}

// mu_r's error from the fit: for one parameter it is |dmu_r/dc*| stderr; past a cap it is
// the sensitivity of the tangent continuation, checked by differencing the regularised law.
TEST(ClosureFit, PropagatedStandardError) {
  std::mt19937_64 engine(5);
  const FitData data = synthetic(*make("maron-pierce", 0.77, 2.0), grid(0.05, 0.6), 0.04, engine);
  FitOptions options;
  options.bootstrap_samples = 0;
  const ModelFit fit = fit_model("maron-pierce", data, options);
  const double c_star = fit.statistics.parameter_values[0], se = fit.statistics.parameter_stderr[0];
  const double g = law_derivatives("maron-pierce", 0.4, c_star, 2.0).d_c_star;
  EXPECT_NEAR(propagated_stderr(*fit.closure, fit.statistics, 0.4), std::fabs(g) * se, 1e-12);
  const auto reg = fit.closure->regularized(0.7);
  const double h = 1e-6;
  const double fd = (make("maron-pierce", c_star + h, 2)->regularized(0.7)->relative_viscosity(0.9) -
                     make("maron-pierce", c_star - h, 2)->regularized(0.7)->relative_viscosity(0.9)) /
                    (2 * h);
  EXPECT_NEAR(propagated_stderr(*reg, fit.statistics, 0.9) / (std::fabs(fd) * se), 1.0, 1e-5);
  EXPECT_THROW(propagated_stderr(*fit.closure, fit.statistics, 0.9), DomainError);
}

// The far end: data from Einstein (no divergence) make Mooney's c* run to the search bound,
// and the fit says so instead of reporting a meaningless error.
TEST(ClosureFit, UnboundedParameterIsFlagged) {
  const auto einstein = make("einstein", 0, 2.0);
  FitOptions options;
  options.bootstrap_samples = 0;
  const ModelFit fit = fit_model("maron-pierce", noiseless(*einstein, grid(0.05, 0.3)), options);
  EXPECT_TRUE(std::isfinite(fit.statistics.chi2));
  const ModelFit mooney = fit_model("mooney", noiseless(*make("mooney", 50.0, 2.0), grid(0.05, 0.3)), options);
  EXPECT_NEAR(mooney.statistics.parameter_values[0], 50.0, 1e-3);  // far but bounded: recovered
  options.c_star_max = 10.0;
  const ModelFit bounded = fit_model("mooney", noiseless(*make("mooney", 50.0, 2.0), grid(0.05, 0.3)), options);
  EXPECT_TRUE(bounded.at_bound);
  EXPECT_NE(fit_report({}, FitData{}, options).find("ranked by"), std::string::npos);
}

TEST(ClosureFit, BadDataNameTheEntry) {
  FitData data{{0.1, 0.2, 0.3}, {1.3, 1.8, 2.7}, {0.01, 0.0, 0.02}, "table.csv"};
  try {
    fit_model("maron-pierce", data);
    FAIL();
  } catch (const suspension::InputError& e) {
    EXPECT_EQ(e.file(), "table.csv");
    EXPECT_EQ(e.key(), "sigma[1]");
    EXPECT_EQ(e.value(), "0");
  }
  data.sigma[1] = 0.01;
  data.c[2] = 1.2;
  EXPECT_THROW(fit_model("maron-pierce", data), suspension::InputError);
  data.c[2] = 0.3;
  data.mu_r[0] = -1;
  EXPECT_THROW(fit_model("maron-pierce", data), suspension::InputError);
  data.mu_r[0] = 1.3;
  data.mu_r.pop_back();
  EXPECT_THROW(fit_model("maron-pierce", data), suspension::InputError);
  // Too few points for the parameters: 2 points, c* and A.
  FitData two{{0.1, 0.2}, {1.3, 1.8}, {0.01, 0.01}, "two.csv"};
  FitOptions fit_A;
  fit_A.fit_A = true;
  try {
    fit_model("krieger-dougherty", two, fit_A);
    FAIL();
  } catch (const suspension::InputError& e) {
    EXPECT_EQ(e.key(), "points");
  }
  EXPECT_THROW(fit_model("no-such-model", two), suspension::InputError);
  FitOptions bad;
  bad.confidence = 1.5;
  EXPECT_THROW(fit_model("maron-pierce", two, bad), suspension::InputError);
}

TEST(ClosureFit, ReadsCsvTables) {
  TempDir dir;
  {
    std::ofstream(dir / "plain.csv") << "# a comment\n0,1,0\n0.1,1.32,0.02\n0.2, 1.83 ,0.03 # trailing\n\n";
    std::ofstream(dir / "named.csv") << "mu_r_stderr;n;c;mu_r\n0.02;5;0.1;1.32\n0.03;5;0.2;1.83\n";
    std::ofstream(dir / "blank.txt") << "c mu_r sigma\n0.1 1.32 0.02\n0.2 1.83 0.03\n";
    std::ofstream(dir / "bad.csv") << "c,mu_r,sigma\n0.1,1.32,0.02\n0.2,x,0.03\n";
    std::ofstream(dir / "short.csv") << "0.1,1.32\n";
    std::ofstream(dir / "header.csv") << "conc,visc,err\n0.1,1.32,0.02\n";
    std::ofstream(dir / "empty.csv") << "# nothing\n";
  }
  const FitData plain = read_table(dir / "plain.csv");
  EXPECT_EQ(plain.c, (std::vector<double>{0, 0.1, 0.2}));
  EXPECT_EQ(plain.mu_r, (std::vector<double>{1, 1.32, 1.83}));
  EXPECT_EQ(plain.sigma, (std::vector<double>{0, 0.02, 0.03}));
  const FitData named = read_table(dir / "named.csv");
  EXPECT_EQ(named.c, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(named.mu_r, (std::vector<double>{1.32, 1.83}));
  EXPECT_EQ(named.sigma, (std::vector<double>{0.02, 0.03}));
  EXPECT_EQ(read_table(dir / "blank.txt").sigma, (std::vector<double>{0.02, 0.03}));
  try {
    read_table(dir / "bad.csv");
    FAIL();
  } catch (const suspension::InputError& e) {
    EXPECT_EQ(e.key(), "line 3, column 2");
    EXPECT_EQ(e.value(), "x");
  }
  EXPECT_THROW(read_table(dir / "short.csv"), suspension::InputError);
  EXPECT_THROW(read_table(dir / "header.csv"), suspension::InputError);
  EXPECT_THROW(read_table(dir / "empty.csv"), suspension::InputError);
  EXPECT_THROW(read_table(dir / "absent.csv"), suspension::InputError);
}

TEST(ClosureFit, ReadsHdf5Tables) {
  TempDir dir;
  {
    auto file = suspension::h5::File::create(dir / "table.h5");
    file.write("/table/c", std::vector<double>{0.0, 0.1, 0.2}, "1");
    file.write("/table/mu_r", std::vector<double>{1.0, 1.32, 1.83}, "1");
    file.write("/table/mu_r_stderr", std::vector<double>{0.0, 0.02, 0.03}, "1");
    file.write("/pd/table/c", std::vector<double>{0.1}, "1");
    file.close();
  }
  const FitData data = read_table(dir / "table.h5");
  EXPECT_EQ(data.c, (std::vector<double>{0, 0.1, 0.2}));
  EXPECT_EQ(data.sigma, (std::vector<double>{0, 0.02, 0.03}));
  EXPECT_NE(data.source.find(":/table"), std::string::npos);
  try {
    read_table(dir / "table.h5", "/pd/table");
    FAIL();
  } catch (const suspension::InputError& e) {
    EXPECT_EQ(e.key(), "/pd/table/mu_r");
    EXPECT_EQ(e.value(), "<absent>");
  }
}

}  // namespace
