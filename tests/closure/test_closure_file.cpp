// The closure file: exact round trips for every model, and clear errors for bad files
// (each names the file, the key, the bad value and the allowed range).
#include <gtest/gtest.h>
#include <suspension/closure.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "support/temp_dir.hpp"

namespace {

using namespace suspension::closure;
using TempDir = test_support::TempDir;

ClosureFile example(std::unique_ptr<Closure> closure) {
  ClosureFile file;
  file.closure = std::move(closure);
  file.mu0 = 1.0e-3;
  file.mu0_units = "Pa s";
  file.dimension = Dimension::three;
  file.provenance = {"tables/pd.h5:/table", "abc123", "2025-01-01T00:00:00Z", "a note: with colon"};
  return file;
}

void expect_same_law(const Closure& a, const Closure& b) {
  EXPECT_EQ(a.model(), b.model());
  EXPECT_EQ(a.critical_concentration(), b.critical_concentration());
  ASSERT_EQ(a.parameters().size(), b.parameters().size());
  for (std::size_t i = 0; i < a.parameters().size(); ++i) {
    EXPECT_EQ(a.parameters()[i].name, b.parameters()[i].name);
    EXPECT_EQ(a.parameters()[i].value, b.parameters()[i].value);  // bit-exact
  }
  EXPECT_EQ(a.regularization().has_value(), b.regularization().has_value());
  const double end = std::isfinite(a.domain_end()) ? a.domain_end() : 1.0;
  for (int i = 0; i < 100; ++i) {
    const double c = end * i / 100.0;
    EXPECT_EQ(a.relative_viscosity(c), b.relative_viscosity(c)) << c;
  }
}

TEST(ClosureFile, RoundTripsEveryModelExactly) {
  TempDir dir;
  std::vector<std::unique_ptr<Closure>> closures;
  closures.push_back(make("einstein", 0, 2.5));
  closures.push_back(make("mooney", 0.987654321, 2.1));
  closures.push_back(make("maron-pierce", 0.7722012814249235, 2));
  closures.push_back(make("krieger-dougherty", 0.67, 2.5)->regularized(0.6));
  closures.push_back(make("eilers", 0.6, 2.5)->regularized(0.57));
  closures.push_back(make_tabulated({0, 0.1, 0.3, 0.6}, {1, 1.3216, 2.684019918515165, 20.52}));
  closures.push_back(make_tabulated({0, 0.1, 0.3, 0.6}, {1, 1.3, 2.7, 20.5})->regularized(0.55));
  for (const auto& closure : closures) {
    SCOPED_TRACE(closure->model());
    const auto path = dir / (closure->model() + ".yaml");
    save(example(closure->clone()), path);
    const ClosureFile back = load(path);
    expect_same_law(*closure, *back.closure);
    EXPECT_EQ(back.mu0, 1.0e-3);
    EXPECT_EQ(back.mu0_units, "Pa s");
    EXPECT_EQ(back.dimension, Dimension::three);
    EXPECT_EQ(back.provenance.table, "tables/pd.h5:/table");
    EXPECT_EQ(back.provenance.commit, "abc123");
    EXPECT_EQ(back.provenance.notes, "a note: with colon");
    EXPECT_FALSE(back.fit.has_value());
    if (closure->regularization()) {
      EXPECT_EQ(back.closure->regularization()->c_cap, closure->regularization()->c_cap);
    }
    // Saving the loaded file gives the same text.
    EXPECT_EQ(to_yaml(back), to_yaml(example(closure->clone())));
  }
}

TEST(ClosureFile, RoundTripsFitStatistics) {
  ClosureFile file = example(make("krieger-dougherty", 0.671, 2.2));
  FitStatistics s;
  s.chi2 = 12.5;
  s.chi2_per_dof = 1.25;
  s.aic = 16.5;
  s.aicc = s.aic + 2.0 * 2 * 3 / (12 - 2 - 1);  // consistent: load() checks these
  s.bic = s.chi2 + 2 * std::log(12.0);
  s.points = 12;
  s.dof = 10;
  s.parameter_names = {"c_star", "A"};
  s.parameter_values = {0.671, 2.2};
  s.parameter_stderr = {0.004, 0.05};
  s.parameter_systematic = {0.012, std::numeric_limits<double>::quiet_NaN()};
  s.ci_low = {0.663, 2.1};
  s.ci_high = {0.679, 2.3};
  s.covariance = {1.6e-5, -1e-5, -1e-5, 2.5e-3};
  s.bootstrap_samples = 999;
  s.seed = 42;
  s.errors_scaled = true;
  s.criterion = "bic";
  s.rank = 2;
  file.fit = s;
  file.valid_range = ValidRange{0.05, 0.6};
  file.concentration_axis = ConcentrationAxis::effective;
  EXPECT_TRUE(fit_inconsistencies(s).empty());
  const ClosureFile back = load_string(to_yaml(file), "<test>");
  ASSERT_TRUE(back.fit.has_value());
  ASSERT_TRUE(back.valid_range.has_value());
  EXPECT_EQ(back.valid_range->lo, 0.05);
  EXPECT_EQ(back.valid_range->hi, 0.6);
  EXPECT_EQ(back.concentration_axis, ConcentrationAxis::effective);
  EXPECT_EQ(back.fit->parameter_systematic[0], 0.012);
  EXPECT_TRUE(std::isnan(back.fit->parameter_systematic[1]));  // unknown: not written
  const FitStatistics& b = *back.fit;
  EXPECT_EQ(b.chi2, s.chi2);
  EXPECT_EQ(b.aicc, s.aicc);
  EXPECT_EQ(b.bic, s.bic);
  EXPECT_EQ(b.points, 12);
  EXPECT_EQ(b.dof, 10);
  EXPECT_EQ(b.parameter_names, s.parameter_names);
  EXPECT_EQ(b.parameter_values, s.parameter_values);
  EXPECT_EQ(b.parameter_stderr, s.parameter_stderr);
  EXPECT_EQ(b.ci_low, s.ci_low);
  EXPECT_EQ(b.ci_high, s.ci_high);
  EXPECT_EQ(b.covariance, s.covariance);
  EXPECT_EQ(b.bootstrap_samples, 999);
  EXPECT_EQ(b.seed, 42);
  EXPECT_TRUE(b.errors_scaled);
  EXPECT_EQ(b.criterion, "bic");
  EXPECT_EQ(b.rank, 2);
}

TEST(ClosureFile, MinimalHandWrittenFile) {
  const ClosureFile file = load_string(
      "model: maron-pierce\nparameters: {c_star: 0.77}\nmu0: {value: 0.1, units: Pa s}\n", "<test>");
  EXPECT_NEAR(file.closure->relative_viscosity(0.3), 2.68402, 5e-6);
  EXPECT_EQ(file.dimension, Dimension::two);
  EXPECT_EQ(file.mu0, 0.1);
  // A defaults to the dimension's Einstein coefficient.
  const ClosureFile kd = load_string(
      "model: krieger-dougherty\ndimension: 3D\nparameters: {c_star: 0.63}\nmu0: {value: 1, units: Pa s}\n",
      "<test>");
  EXPECT_EQ(kd.closure->einstein_coefficient(), 2.5);
}

struct BadFile {
  std::string text, key, value, allowed_part;
};

// Every bad file names the key, the value and the allowed range.
TEST(ClosureFile, BadFilesGiveClearErrors) {
  const std::string mu0 = "mu0: {value: 1.0e-3, units: Pa s}\n";
  const std::vector<BadFile> cases{
      {"model: maron-peirce\nparameters: {c_star: 0.77}\n" + mu0, "model", "maron-peirce", "maron-pierce"},
      {"parameters: {c_star: 0.77}\n" + mu0, "model", "<absent>", "models"},
      {"model: maron-pierce\nparameters: {c_star: -0.77}\n" + mu0, "parameters.c_star", "-0.77", "(0, inf)"},
      {"model: maron-pierce\nparameters: {c_star: abc}\n" + mu0, "parameters.c_star", "abc", "number"},
      {"model: maron-pierce\n" + mu0, "parameters", "<absent>", "c_star"},
      {"model: maron-pierce\nparameters: {c_str: 0.77}\n" + mu0, "parameters.c_star", "<absent>", ""},
      {"model: mooney\nparameters: {c_star: 0.99, A: 0}\n" + mu0, "parameters.A", "0", "(0, inf)"},
      {"model: maron-pierce\nparameters: {c_star: 0.77, A: 2}\n" + mu0, "parameters.A", "2", "c_star"},
      {"model: einstein\nparameters: {c_star: 0.77}\n" + mu0, "parameters.c_star", "0.77", "A"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\n", "mu0", "<absent>", "value"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\nmu0: 0.001\n", "mu0", "0.001", "map"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\nmu0: {value: -1, units: Pa s}\n", "mu0.value", "-1", "(0, inf)"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\nmu0: {value: 1}\n", "mu0.units", "<absent>", "string"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\ndimension: 4D\n" + mu0, "dimension", "4D", "2D | 3D"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\nregularization: {c_cap: 0.8}\n" + mu0,
       "regularization.c_cap", "0.8", "(0, 0.77)"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\nregularisation: {c_cap: 0.7}\n" + mu0,
       "regularisation", "<a map>", "regularization"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\nformat: suspension-closure/9\n" + mu0, "format",
       "suspension-closure/9", "suspension-closure/1"},
      {"model: tabulated\n" + mu0, "table", "<absent>", "mu_r"},
      {"model: tabulated\ntable: {c: [0, 0.1, 0.2], mu_r: [1, 1.3, 1.2]}\n" + mu0, "table.mu_r[2]", "1.2", ">= 1.3"},
      {"model: tabulated\ntable: {c: [0, 0.1, x], mu_r: [1, 1.3, 1.4]}\n" + mu0, "table.c[2]", "x", "number"},
      {"model: tabulated\nparameters: {c_star: 0.6}\ntable: {c: [0, 0.1], mu_r: [1, 1.3]}\n" + mu0,
       "parameters", "<a map>", "no parameters"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\ntable: {c: [0, 0.1], mu_r: [1, 1.3]}\n" + mu0, "table",
       "<a map>", "tabulated"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\n" + mu0 +
           "fit: {points: 10, dof: 9, chi2: 9, aic: 11, bic: 11, parameters: {c_star: {value: 0.78}}}\n",
       "fit.parameters.c_star.value", "0.78", "0.77"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\n" + mu0 +
           "fit: {points: 10, dof: 11, chi2: 9, aic: 11, bic: 11}\n",
       "fit.dof", "11", "[0, 10]"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\n" + mu0 +
           "fit: {points: 10, dof: 9, chi2: 9, aic: 11, bic: 11, parameters: {A: {value: 2}}}\n",
       "fit.parameters.A", "<a map>", "c_star"},
      // What a fit block claims (issue 18): errors are finite and >= 0, statistics agree.
      {"model: maron-pierce\nparameters: {c_star: 0.77}\n" + mu0 +
           "fit: {points: 10, dof: 9, chi2: 9, aic: 11, bic: 11.30, parameters: {c_star: {value: 0.77, stderr: -5}}}\n",
       "fit.parameters.c_star.stderr", "-5", "[0, inf)"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\n" + mu0 +
           "fit: {points: 10, dof: 9, chi2: 9, aic: 11, bic: 11.30, parameters: {c_star: {value: 0.77, stderr: .inf}}}\n",
       "fit.parameters.c_star.stderr", ".inf", "[0, inf)"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\n" + mu0 +
           "fit: {points: 10, dof: 9, chi2: 9, aic: 11, bic: 11.30, parameters: {c_star: {value: 0.77, systematic: -0.1}}}\n",
       "fit.parameters.c_star.systematic", "-0.1", "[0, inf)"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\n" + mu0 +
           "fit: {points: 10, dof: 9, chi2: 9, aic: 11, bic: 11.30, parameters: {c_star: {value: 0.77, ci_low: 0.8, ci_high: 0.7}}}\n",
       "fit.parameters.c_star.ci_high", "0.7", "ci_low"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\n" + mu0 +
           "fit: {points: 10, dof: 8, chi2: 9, aic: 11, bic: 11.30, parameters: {c_star: {value: 0.77}}}\n",
       "fit.dof", "8", "9 (points - fitted parameters"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\n" + mu0 +
           "fit: {points: 10, dof: 9, chi2: 9, chi2_per_dof: 2, aic: 11, bic: 11.30, parameters: {c_star: {value: 0.77}}}\n",
       "fit.chi2_per_dof", "2", "1 within 1 %"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\n" + mu0 +
           "fit: {points: 10, dof: 9, chi2: 9, aic: 15, bic: 11.30, parameters: {c_star: {value: 0.77}}}\n",
       "fit.aic", "15", "11 within 1 %"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\n" + mu0 +
           "fit: {points: 10, dof: 9, chi2: 9, aic: 11, bic: 11.30, parameters: {c_star: {value: 0.77, stderr: 0.01}}, covariance: [4.0e-4]}\n",
       "fit.parameters.c_star.stderr", "0.01", "0.02 within 1 %"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\n" + mu0 +
           "fit: {points: 10, dof: 9, chi2: 9, aic: 11, bic: 11.30, parameters: {c_star: {value: 0.77}}, covariance: [-1]}\n",
       "fit.covariance", "-1", "variance >= 0"},
      // Where the closure holds.
      {"model: maron-pierce\nparameters: {c_star: 0.77}\nvalid_range: [0.1, 0.8]\n" + mu0, "valid_range",
       "[0.1, 0.8]", "hi <= 0.77"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\nvalid_range: [0.4, 0.1]\n" + mu0, "valid_range",
       "[0.4, 0.1]", "lo < hi"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\nvalid_range: [0.1]\n" + mu0, "valid_range",
       "[0.1]", "[lo, hi]"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\nconcentration_axis: true\n" + mu0,
       "concentration_axis", "true", "nominal | effective"},
      {"model: boyer\nparameters: {mu1: -0.3}\n" + mu0, "parameters.mu1", "-0.3", "(0, inf)"},
      {"model: zarraga\nparameters: {c_star: 0.62, A: 2.5}\n" + mu0, "parameters.A", "2.5", "c_star"},
      {"model: maron-pierce\nparameters: {c_star: 0.77}\n" + mu0 + "provenance: {table: t, comit: x}\n",
       "provenance.comit", "x", "commit"},
  };
  for (const BadFile& bad : cases) {
    SCOPED_TRACE(bad.text);
    try {
      load_string(bad.text, "bad.yaml");
      ADD_FAILURE() << "no error";
    } catch (const suspension::InputError& e) {
      EXPECT_EQ(e.file(), "bad.yaml") << e.what();
      EXPECT_EQ(e.key(), bad.key) << e.what();
      EXPECT_EQ(e.value(), bad.value) << e.what();
      EXPECT_NE(e.allowed().find(bad.allowed_part), std::string::npos) << e.what();
      const std::string message = e.what();
      EXPECT_NE(message.find("bad.yaml"), std::string::npos);
    }
  }
}

// The keys issue 12 defines (dimension, concentration_axis, valid_range, systematic) are
// optional: a file without them loads with documented defaults.
TEST(ClosureFile, WhereItHoldsDefaults) {
  const std::string mu0 = "mu0: {value: 1.0e-3, units: Pa s}\n";
  const ClosureFile old = load_string("model: maron-pierce\nparameters: {c_star: 0.77}\n" + mu0, "<t>");
  EXPECT_EQ(old.dimension, Dimension::two);
  EXPECT_EQ(old.concentration_axis, ConcentrationAxis::nominal);
  EXPECT_FALSE(old.valid_range.has_value());
  EXPECT_EQ(valid_range(old).lo, 0.0);
  EXPECT_EQ(valid_range(old).hi, 0.77);
  // The 3D laws default to 3D; `dimension: 2` / `3` are accepted beside 2D / 3D.
  const ClosureFile boyer = load_string("model: boyer\nparameters: {mu2: 0.8}\n" + mu0, "<t>");
  EXPECT_EQ(boyer.dimension, Dimension::three);
  EXPECT_EQ(boyer.closure->critical_concentration(), 0.585);
  EXPECT_EQ(boyer.closure->parameters()[2].value, 0.8);
  EXPECT_EQ(load_string("model: thomas\ndimension: 2\n" + mu0, "<t>").dimension, Dimension::two);
  const ClosureFile ranged = load_string(
      "model: maron-pierce\nparameters: {c_star: 0.77}\nvalid_range: [0.05, 0.6]\n"
      "concentration_axis: effective\ndimension: 3\n" + mu0, "<t>");
  EXPECT_EQ(ranged.dimension, Dimension::three);
  EXPECT_EQ(valid_range(ranged).lo, 0.05);
  EXPECT_EQ(valid_range(ranged).hi, 0.6);
  EXPECT_FALSE(valid_range(ranged).contains(0.65));
  // Every shipped closure file still loads, and its fit statistics agree to round-off.
  for (const auto& entry : std::filesystem::directory_iterator(SUSPENSION_SOURCE_DIR "/tables")) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 13 || name.compare(name.size() - 13, 13, "-closure.yaml") != 0) continue;
    SCOPED_TRACE(name);
    const ClosureFile shipped = load(entry.path());
    if (shipped.fit) {
      EXPECT_TRUE(fit_inconsistencies(*shipped.fit).empty());
    }
  }
}

// Small disagreements (a hand-rounded file) load, and fit_inconsistencies names them.
TEST(ClosureFile, RoundedStatisticsAreReportedNotRejected) {
  const ClosureFile file = load_string(
      "model: maron-pierce\nparameters: {c_star: 0.77}\nmu0: {value: 1, units: Pa s}\n"
      "fit: {points: 12, dof: 11, chi2: 15.12, chi2_per_dof: 1.374, aic: 17.12, aicc: 17.52, bic: 17.60,\n"
      "      parameters: {c_star: {value: 0.77, stderr: 0.00306}}, covariance: [9.354e-06]}\n",
      "<t>");
  const std::vector<std::string> notes = fit_inconsistencies(*file.fit);
  ASSERT_EQ(notes.size(), 3u);  // chi2_per_dof, bic, stderr (aic, aicc exact)
  EXPECT_NE(notes[0].find("fit.chi2_per_dof = 1.374"), std::string::npos) << notes[0];
  EXPECT_NE(notes[2].find("stderr"), std::string::npos) << notes[2];
}

TEST(ClosureFile, MissingAndInvalidFiles) {
  TempDir dir;
  EXPECT_THROW(load(dir / "absent.yaml"), suspension::InputError);
  {
    std::ofstream(dir / "broken.yaml") << "model: [maron-pierce\n";
  }
  try {
    load(dir / "broken.yaml");
    FAIL();
  } catch (const suspension::Error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.yaml"), std::string::npos) << e.what();
  }
  {
    std::ofstream(dir / "scalar.yaml") << "maron-pierce\n";
  }
  EXPECT_THROW(load(dir / "scalar.yaml"), suspension::InputError);
}

// save() goes through a temporary file: a failed save leaves the old file intact and no
// temporary behind.
TEST(ClosureFile, SaveIsAtomic) {
  TempDir dir;
  const auto path = dir / "closure.yaml";
  save(example(make("maron-pierce", 0.77, 2)), path);
  const std::string before = to_yaml(load(path));
  ClosureFile empty;  // no closure: to_yaml throws before anything is written
  EXPECT_THROW(save(empty, path), suspension::Error);
  EXPECT_EQ(to_yaml(load(path)), before);
  int entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 1);
  // Writing into a directory that does not exist fails with an error, not a crash.
  EXPECT_THROW(save(example(make("maron-pierce", 0.77, 2)), dir / "no" / "such" / "x.yaml"),
               suspension::Error);
}

}  // namespace
