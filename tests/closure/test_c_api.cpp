// The C API: the acceptance numbers through C, return codes and messages for every kind of
// failure, NULL handling, thread-local error messages, concurrent evaluation.
#include <gtest/gtest.h>
#include <suspension/closure.h>
#include <suspension/closure.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "support/temp_dir.hpp"

namespace {

using TempDir = test_support::TempDir;

struct Handle {
  suspension_closure* p = nullptr;
  ~Handle() { suspension_closure_close(p); }
};

TEST(ClosureCApi, MaronPierceAcceptanceValues) {
  Handle mp;
  ASSERT_EQ(suspension_closure_make("maron-pierce", 0.77, 2.0, &mp.p), SUSPENSION_OK);
  double mu = 0, dmu = 0;
  ASSERT_EQ(suspension_closure_eval(mp.p, 0.3, &mu, &dmu), SUSPENSION_OK);
  EXPECT_NEAR(mu, 2.68402, 5e-6);
  EXPECT_NEAR(dmu, 11.4214, 5e-5);
  EXPECT_STREQ(suspension_closure_model(mp.p), "maron-pierce");
  double c_star = 0, c_cap = 0;
  EXPECT_EQ(suspension_closure_c_star(mp.p, &c_star), SUSPENSION_OK);
  EXPECT_EQ(c_star, 0.77);
  EXPECT_EQ(suspension_closure_c_cap(mp.p, &c_cap), SUSPENSION_OK);
  EXPECT_EQ(c_cap, std::numeric_limits<double>::infinity());
  // Either output may be NULL.
  EXPECT_EQ(suspension_closure_eval(mp.p, 0.3, nullptr, &dmu), SUSPENSION_OK);
  EXPECT_EQ(suspension_closure_eval(mp.p, 0.3, &mu, nullptr), SUSPENSION_OK);
  double mu0 = 0;
  const char* units = nullptr;
  EXPECT_EQ(suspension_closure_mu0(mp.p, &mu0, &units), SUSPENSION_OK);
  EXPECT_EQ(mu0, 1.0);
  EXPECT_STREQ(units, "1");
}

TEST(ClosureCApi, SameValuesAsCpp) {
  for (const std::string& model : suspension::closure::analytic_models()) {
    Handle h;
    ASSERT_EQ(suspension_closure_make(model.c_str(), 0.7, 2.5, &h.p), SUSPENSION_OK) << model;
    const auto law = suspension::closure::make(model, 0.7, 2.5);
    for (double c : {0.0, 0.1, 0.35, 0.69}) {
      double mu = 0, dmu = 0;
      ASSERT_EQ(suspension_closure_eval(h.p, c, &mu, &dmu), SUSPENSION_OK);
      EXPECT_EQ(mu, law->evaluate(c).relative_viscosity);
      EXPECT_EQ(dmu, law->evaluate(c).derivative);
    }
  }
}

TEST(ClosureCApi, ErrorsReturnCodesAndMessages) {
  suspension_closure* none = nullptr;
  EXPECT_EQ(suspension_closure_make("maron-peirce", 0.77, 2.0, &none), SUSPENSION_ERROR_ARGUMENT);
  EXPECT_EQ(none, nullptr);  // outputs untouched on failure
  EXPECT_NE(std::string(suspension_last_error()).find("maron-peirce"), std::string::npos);
  EXPECT_EQ(suspension_closure_make("mooney", -1.0, 2.0, &none), SUSPENSION_ERROR_ARGUMENT);
  EXPECT_NE(std::string(suspension_last_error()).find("c_star"), std::string::npos);

  Handle mp;
  ASSERT_EQ(suspension_closure_make("maron-pierce", 0.77, 2.0, &mp.p), SUSPENSION_OK);
  double mu = -7;
  EXPECT_EQ(suspension_closure_eval(mp.p, 0.8, &mu, nullptr), SUSPENSION_ERROR_DOMAIN);
  EXPECT_EQ(mu, -7);
  EXPECT_NE(std::string(suspension_last_error()).find("0.8"), std::string::npos) << suspension_last_error();
  EXPECT_EQ(suspension_closure_eval(mp.p, -0.1, &mu, nullptr), SUSPENSION_ERROR_DOMAIN);
  EXPECT_EQ(suspension_closure_eval(mp.p, std::nan(""), &mu, nullptr), SUSPENSION_ERROR_DOMAIN);
  EXPECT_EQ(suspension_closure_regularize(mp.p, 0.9), SUSPENSION_ERROR_ARGUMENT);
  EXPECT_NE(std::string(suspension_last_error()).find("c_cap"), std::string::npos);

  // NULL arguments.
  EXPECT_EQ(suspension_closure_make(nullptr, 0.77, 2.0, &none), SUSPENSION_ERROR_ARGUMENT);
  EXPECT_EQ(suspension_closure_make("maron-pierce", 0.77, 2.0, nullptr), SUSPENSION_ERROR_ARGUMENT);
  EXPECT_EQ(suspension_closure_eval(nullptr, 0.3, &mu, nullptr), SUSPENSION_ERROR_ARGUMENT);
  EXPECT_NE(std::string(suspension_last_error()).find("closure"), std::string::npos);
  EXPECT_EQ(suspension_closure_model(nullptr), nullptr);
  EXPECT_EQ(suspension_closure_open(nullptr, &none), SUSPENSION_ERROR_ARGUMENT);
  EXPECT_EQ(suspension_closure_regularize(nullptr, 0.5), SUSPENSION_ERROR_ARGUMENT);
  EXPECT_EQ(suspension_closure_c_star(mp.p, nullptr), SUSPENSION_ERROR_ARGUMENT);
  suspension_closure_close(nullptr);  // allowed
}

TEST(ClosureCApi, RegularizeInPlace) {
  Handle mp;
  ASSERT_EQ(suspension_closure_make("maron-pierce", 0.77, 2.0, &mp.p), SUSPENSION_OK);
  ASSERT_EQ(suspension_closure_regularize(mp.p, 0.7), SUSPENSION_OK);
  double c_cap = 0, mu = 0, dmu = 0;
  EXPECT_EQ(suspension_closure_c_cap(mp.p, &c_cap), SUSPENSION_OK);
  EXPECT_EQ(c_cap, 0.7);
  ASSERT_EQ(suspension_closure_eval(mp.p, 0.9, &mu, &dmu), SUSPENSION_OK);
  const auto law = suspension::closure::make("maron-pierce", 0.77, 2.0);
  const auto at_cap = law->evaluate(0.7);
  EXPECT_DOUBLE_EQ(dmu, at_cap.derivative);
  EXPECT_DOUBLE_EQ(mu, at_cap.relative_viscosity + at_cap.derivative * 0.2);
}

TEST(ClosureCApi, TabulatedAndArrays) {
  const double c[] = {0.0, 0.2, 0.4, 0.6};
  const double mu[] = {1.0, 1.8, 4.3, 20.5};
  Handle table;
  ASSERT_EQ(suspension_closure_make_tabulated(c, mu, 4, &table.p), SUSPENSION_OK);
  EXPECT_STREQ(suspension_closure_model(table.p), "tabulated");
  double out[4], slope[4];
  ASSERT_EQ(suspension_closure_eval_n(table.p, c, 4, out, slope), SUSPENSION_OK);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(out[i], mu[i], 1e-14 * mu[i]);
  const double bad[] = {0.1, 0.7};
  EXPECT_EQ(suspension_closure_eval_n(table.p, bad, 2, out, nullptr), SUSPENSION_ERROR_DOMAIN);
  EXPECT_NE(std::string(suspension_last_error()).find("c[1]"), std::string::npos) << suspension_last_error();
  const double decreasing[] = {1.0, 1.8, 1.7, 20.5};
  suspension_closure* none = nullptr;
  EXPECT_EQ(suspension_closure_make_tabulated(c, decreasing, 4, &none), SUSPENSION_ERROR_ARGUMENT);
  EXPECT_NE(std::string(suspension_last_error()).find("table.mu_r[2]"), std::string::npos);
}

TEST(ClosureCApi, OpenClosureFile) {
  TempDir dir;
  {
    std::ofstream(dir / "mp.yaml") << "model: maron-pierce\nparameters: {c_star: 0.77}\n"
                                      "mu0: {value: 0.001, units: Pa s}\nregularization: {c_cap: 0.73}\n";
    std::ofstream(dir / "bad.yaml") << "model: maron-pierce\nparameters: {c_star: 1.5e}\n"
                                       "mu0: {value: 0.001, units: Pa s}\n";
  }
  Handle mp;
  ASSERT_EQ(suspension_closure_open((dir / "mp.yaml").c_str(), &mp.p), SUSPENSION_OK) << suspension_last_error();
  double mu = 0, mu0 = 0, c_cap = 0;
  const char* units = nullptr;
  EXPECT_EQ(suspension_closure_eval(mp.p, 0.3, &mu, nullptr), SUSPENSION_OK);
  EXPECT_NEAR(mu, 2.68402, 5e-6);
  EXPECT_EQ(suspension_closure_mu0(mp.p, &mu0, &units), SUSPENSION_OK);
  EXPECT_EQ(mu0, 0.001);
  EXPECT_STREQ(units, "Pa s");
  EXPECT_EQ(suspension_closure_c_cap(mp.p, &c_cap), SUSPENSION_OK);
  EXPECT_EQ(c_cap, 0.73);

  suspension_closure* none = nullptr;
  EXPECT_EQ(suspension_closure_open((dir / "bad.yaml").c_str(), &none), SUSPENSION_ERROR_FILE);
  const std::string message = suspension_last_error();
  EXPECT_NE(message.find("bad.yaml"), std::string::npos) << message;
  EXPECT_NE(message.find("parameters.c_star"), std::string::npos) << message;
  EXPECT_NE(message.find("1.5e"), std::string::npos) << message;
  EXPECT_EQ(suspension_closure_open((dir / "absent.yaml").c_str(), &none), SUSPENSION_ERROR_FILE);
  EXPECT_NE(std::string(suspension_last_error()).find("absent.yaml"), std::string::npos);
}

// Where a closure holds and its dimension: [0, c*) made by name (hi = +inf without a c*), a
// file's valid_range; 3D for the laws of other codes, the file's dimension otherwise.
TEST(ClosureCApi, ValidRangeAndDimension) {
  const double inf = std::numeric_limits<double>::infinity();
  struct Expect { const char* model; double c_star, hi; int dimension; };
  for (const Expect& e : {Expect{"maron-pierce", 0.77, 0.77, 2}, Expect{"einstein", 0.77, inf, 2},
                          Expect{"thomas", 0.77, inf, 3}, Expect{"zarraga", 0.62, 0.62, 3},
                          Expect{"boyer", 0.585, 0.585, 3}, Expect{"eilers", 0.6, 0.6, 2}}) {
    SCOPED_TRACE(e.model);
    Handle h;
    ASSERT_EQ(suspension_closure_make(e.model, e.c_star, 2.5, &h.p), SUSPENSION_OK);
    double lo = -1, hi = -1;
    int dimension = 0;
    EXPECT_EQ(suspension_closure_valid_range(h.p, &lo, &hi), SUSPENSION_OK);
    EXPECT_EQ(lo, 0.0);
    EXPECT_EQ(hi, e.hi);
    EXPECT_EQ(suspension_closure_dimension(h.p, &dimension), SUSPENSION_OK);
    EXPECT_EQ(dimension, e.dimension);
    // A regularisation does not widen where the law holds.
    if (std::isfinite(e.hi)) {
      ASSERT_EQ(suspension_closure_regularize(h.p, 0.9 * e.c_star), SUSPENSION_OK);
      EXPECT_EQ(suspension_closure_valid_range(h.p, &lo, &hi), SUSPENSION_OK);
      EXPECT_EQ(hi, e.hi);
    }
    EXPECT_EQ(suspension_closure_valid_range(h.p, nullptr, &hi), SUSPENSION_ERROR_ARGUMENT);
    EXPECT_EQ(suspension_closure_dimension(h.p, nullptr), SUSPENSION_ERROR_ARGUMENT);
  }
  double lo = 0, hi = 0;
  int dimension = 0;
  EXPECT_EQ(suspension_closure_valid_range(nullptr, &lo, &hi), SUSPENSION_ERROR_ARGUMENT);
  EXPECT_EQ(suspension_closure_dimension(nullptr, &dimension), SUSPENSION_ERROR_ARGUMENT);
  TempDir dir;
  std::ofstream(dir / "ranged.yaml") << "model: maron-pierce\nparameters: {c_star: 0.77}\n"
                                        "dimension: 3D\nvalid_range: [0.05, 0.6]\n"
                                        "mu0: {value: 0.001, units: Pa s}\n";
  Handle file;
  ASSERT_EQ(suspension_closure_open((dir / "ranged.yaml").c_str(), &file.p), SUSPENSION_OK)
      << suspension_last_error();
  EXPECT_EQ(suspension_closure_valid_range(file.p, &lo, &hi), SUSPENSION_OK);
  EXPECT_EQ(lo, 0.05);
  EXPECT_EQ(hi, 0.6);
  EXPECT_EQ(suspension_closure_dimension(file.p, &dimension), SUSPENSION_OK);
  EXPECT_EQ(dimension, 3);
}

// The message is per thread: a failure in one thread does not overwrite another's.
TEST(ClosureCApi, LastErrorIsThreadLocal) {
  suspension_closure* none = nullptr;
  ASSERT_NE(suspension_closure_make("first-bad-name", 0.7, 2, &none), SUSPENSION_OK);
  std::string other;
  std::thread worker([&] {
    suspension_closure* x = nullptr;
    EXPECT_STREQ(suspension_last_error(), "");
    suspension_closure_make("second-bad-name", 0.7, 2, &x);
    other = suspension_last_error();
  });
  worker.join();
  EXPECT_NE(other.find("second-bad-name"), std::string::npos);
  EXPECT_NE(std::string(suspension_last_error()).find("first-bad-name"), std::string::npos);
}

// One closure evaluated from several threads at once gives the serial results.
TEST(ClosureCApi, ConcurrentEvaluation) {
  Handle kd;
  ASSERT_EQ(suspension_closure_make("krieger-dougherty", 0.67, 2.0, &kd.p), SUSPENSION_OK);
  std::vector<double> serial(1000);
  for (int i = 0; i < 1000; ++i) suspension_closure_eval(kd.p, 0.6 * i / 1000.0, &serial[i], nullptr);
  std::vector<std::thread> threads;
  std::vector<int> mismatches(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 1000; ++i) {
        double mu = 0;
        suspension_closure_eval(kd.p, 0.6 * i / 1000.0, &mu, nullptr);
        if (mu != serial[i]) ++mismatches[t];
      }
    });
  }
  for (auto& thread : threads) thread.join();
  for (int m : mismatches) EXPECT_EQ(m, 0);
}

}  // namespace
