// Error against CPU-hours from sub-campaigns, on synthetic run files with a known answer:
// v_av series drawn so that mu_r follows Maron-Pierce c* = 0.77, with a 3 % placement
// spread between realizations and 5 % white noise per sample. The full campaign must find
// c* within 4 of its standard errors; more realizations must cost more and give a smaller
// error; shorter windows must cost less.
#include <suspension/campaign/error_vs_cost.hpp>
#include <suspension/closure.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/io/plot.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "support/temp_dir.hpp"

namespace {

using namespace suspension;

// A result file with the few datasets read_steady_series needs.
void write_run(const std::filesystem::path& path, double mu, std::mt19937_64& engine) {
  constexpr std::size_t samples = 4096, start = 256;
  // rho g L^2 / 12 = 1: eq. (5) gives mu = 1 / v_av.
  const double density = 1.0, length = 10.0, body_force = 12.0 / (length * length);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> time(samples), wall(samples), v(samples);
  for (std::size_t i = 0; i < samples; ++i) {
    time[i] = static_cast<double>(i);
    wall[i] = 0.01 * static_cast<double>(i);
    const double relax = i < start ? 1.0 + 0.5 * std::exp(-static_cast<double>(i) / 40.0) : 1.0;
    v[i] = relax * (1.0 / mu) * (1.0 + noise(engine));
  }
  auto f = h5::File::create(path);
  f.set_attribute("/", "format", "suspension-channel-result");
  f.write("/series/time", time, "model time");
  f.write("/series/wall_time", wall, "s");
  f.write("/series/v_av", v, "model length/time");
  f.write_scalar("/result/steady_start_time", time[start], "model time");
  f.create_group("/parameters/channel");
  f.set_attribute("/parameters/channel", "density", density);
  f.set_attribute("/parameters/channel", "body_force", body_force);
  f.set_attribute("/parameters/channel", "length", length);
  f.close();
}

TEST(ErrorVsCost, SubCampaignsOfASyntheticMaronPierceCampaign) {
  test_support::TempDir dir("cost");
  campaign::CampaignScene scene;
  scene.name = "cost";
  scene.methods = {"pd"};
  scene.realizations = 5;
  scene.concentrations = {0, 0.1, 0.2, 0.3, 0.4, 0.5};
  const auto law = closure::make("maron-pierce", 0.77, 2.0);
  std::mt19937_64 engine(7);
  std::normal_distribution<double> placement(0.0, 0.03);
  std::vector<campaign::RunRecord> records;
  for (double c : scene.concentrations) {
    for (int r = 1; r <= scene.realizations; ++r) {
      campaign::RunRecord rec;
      rec.group = rec.method = "pd";
      rec.concentration = c;
      rec.realization = r;
      rec.status = "finished";
      rec.viscosity = 1.0;  // finite: the series decide
      rec.threads = 2;
      rec.file = "pd-" + std::to_string(c) + "-" + std::to_string(r) + ".h5";
      write_run(dir.path() / rec.file, 0.8 * law->relative_viscosity(c) * (1 + placement(engine)), engine);
      records.push_back(rec);
    }
  }
  const auto table = campaign::error_vs_cost(scene, records, dir.path());
  ASSERT_EQ(table.rows.size(), 5u * 4u);
  const auto row = [&](int k, double f) {
    for (const auto& r : table.rows) {
      if (r.realizations == k && r.window_fraction == f) return r;
    }
    ADD_FAILURE() << "no row k=" << k << " f=" << f;
    return campaign::CostRow{};
  };
  const auto full = row(5, 1.0);
  ASSERT_TRUE(full.valid);
  EXPECT_EQ(full.points, 5);
  EXPECT_NEAR(full.c_star, 0.77, 4 * full.c_star_stderr);
  // CPU: 30 runs x 2 threads x (2.56 s relaxation + 38.39 s window) = 2457 s.
  EXPECT_NEAR(full.cpu_hours, 30 * 2 * (2.56 + 38.39) / 3600.0, 1e-3);
  EXPECT_LT(row(5, 0.125).cpu_hours, full.cpu_hours);
  EXPECT_LT(row(2, 1.0).cpu_hours, full.cpu_hours);
  // The placement spread (3 %) dominates the within-run error (5 % / sqrt(3840) ~ 0.1 %):
  // five realizations beat two.
  ASSERT_TRUE(row(2, 1.0).valid);
  EXPECT_LT(full.c_star_stderr, row(2, 1.0).c_star_stderr);
  // One realization has the error of one placement, not the tiny within-run error alone:
  // sqrt(5) times that of five (the same spread divided by sqrt(k)), within 20 %.
  ASSERT_TRUE(row(1, 1.0).valid);
  EXPECT_NEAR(row(1, 1.0).c_star_stderr / full.c_star_stderr, std::sqrt(5.0), 0.2 * std::sqrt(5.0));
  EXPECT_TRUE(table.fit_valid) << table.note;
  {
    // fit.max_concentration: c = 0.5 leaves the fit and its runs leave the CPU count;
    // fit.closure_from naming another method leaves no data at all.
    auto narrow = scene;
    narrow.fit.max_concentration = 0.45;
    const auto cut = campaign::error_vs_cost(narrow, records, dir.path());
    ASSERT_EQ(cut.rows.size(), table.rows.size());
    EXPECT_EQ(cut.rows.back().points, 4);
    EXPECT_NEAR(cut.rows.back().cpu_hours, 25 * 2 * (2.56 + 38.39) / 3600.0, 1e-3);
    narrow.fit.closure_from = "sph";
    const auto none = campaign::error_vs_cost(narrow, records, dir.path());
    EXPECT_EQ(none.rows.back().points, 0);
    EXPECT_NE(campaign::error_vs_cost_csv(cut).find("c <= 0.45"), std::string::npos);
  }
  if (plot::available()) {
    campaign::plot_error_vs_cost(table, "synthetic", dir.path() / "cost.png");
    EXPECT_GT(std::filesystem::file_size(dir.path() / "cost.png"), 1000u);
    // To look at it: SUSPENSION_TEST_KEEP=/some/dir keeps a copy.
    if (const char* keep = std::getenv("SUSPENSION_TEST_KEEP")) {
      std::filesystem::copy_file(dir.path() / "cost.png", std::filesystem::path(keep) / "error-vs-cost-synthetic.png",
                                 std::filesystem::copy_options::overwrite_existing);
    }
  }
  const auto csv = campaign::error_vs_cost_csv(table);
  EXPECT_NE(csv.find("realizations,window_fraction,cpu_hours,points,valid,c_star,c_star_stderr"), std::string::npos);
}

}  // namespace
