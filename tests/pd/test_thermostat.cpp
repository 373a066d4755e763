// The Berendsen strip thermostat: acts only in the strip, only on the thermal velocity
// (every bin's momentum unchanged), and relaxes T exactly by the Berendsen law.
#include <suspension/particles/channel_lattice.hpp>
#include <suspension/particles/random.hpp>
#include <suspension/methods/pd/strip_thermostat.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace suspension;
using particles::Kind;

namespace {
struct Fluid {
  particles::ChannelBox box;
  particles::ParticleArrays p;
};

// A 60 x 60 lattice with a shear flow u(y) plus thermal velocities of temperature T.
Fluid sheared_fluid(double mass, double temperature, std::uint64_t seed) {
  Fluid f;
  const auto lattice = particles::make_channel_lattice(60, 1.0, 2);
  f.box = lattice.box;
  particles::Random rng(seed);
  const double sigma = std::sqrt(temperature / mass);  // T = m <|v|^2>/2 = m sigma^2 per 2 components
  for (const auto& s : lattice.fluid) {
    f.p.add(s.x, s.y, Kind::fluid, -1, 0);
    // Box-Muller normal velocities.
    const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
    const double r = std::sqrt(-2 * std::log(u1));
    f.p.vx.back() = 0.3 * s.y * (60 - s.y) / 900.0 + sigma * r * std::cos(6.283185307179586 * u2);
    f.p.vy.back() = sigma * r * std::sin(6.283185307179586 * u2);
  }
  for (const auto& s : lattice.walls) f.p.add(s.x, s.y, Kind::wall, -1, 0);
  return f;
}
}  // namespace

TEST(StripThermostat, OnlyStripOnlyThermalMomentumConserved) {
  const double mass = 0.09, target = 0.01125;
  Fluid f = sheared_fluid(mass, 3 * target, 1);
  pd::StripThermostat::Params tp{5.0, 0.77, target, mass, 60.0};
  pd::StripThermostat thermostat(tp);
  EXPECT_EQ(thermostat.bins(), 12);
  const auto before = f.p;
  // Bin momenta before.
  auto bin_momenta = [&](const particles::ParticleArrays& p) {
    std::vector<double> m(2 * 12, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != Kind::fluid || p.x[i] >= 5.0) continue;
      const auto b = static_cast<std::size_t>(std::min(11, static_cast<int>(p.y[i] / 5.0)));
      m[2 * b] += p.vx[i];
      m[2 * b + 1] += p.vy[i];
    }
    return m;
  };
  const auto m0 = bin_momenta(f.p);
  const double t_before = thermostat.apply(f.p, f.box, 0.0077);
  EXPECT_NEAR(t_before / (3 * target), 1.0, 0.15);  // 300 particles: ~6% noise (1/sqrt(300)), 2.5 sigma
  EXPECT_LT(thermostat.last_lambda(), 1.0);
  const auto m1 = bin_momenta(f.p);
  for (std::size_t k = 0; k < m0.size(); ++k) EXPECT_NEAR(m1[k], m0[k], 1e-12);
  std::size_t changed = 0;
  for (std::size_t i = 0; i < f.p.size(); ++i) {
    if (f.p.x[i] >= 5.0 || f.p.kind[i] != Kind::fluid) {
      EXPECT_EQ(f.p.vx[i], before.vx[i]);  // outside the strip or walls: untouched
      EXPECT_EQ(f.p.vy[i], before.vy[i]);
    } else if (f.p.vx[i] != before.vx[i]) {
      ++changed;
    }
  }
  EXPECT_EQ(changed, 300u);  // 5 columns x 60 rows in the strip x < 5
}

// Berendsen: lambda^2 = 1 + (dt/tau)(T0/T - 1) gives T_{n+1} - T0 = (1 - dt/tau)(T_n - T0)
// exactly (no forces, no motion): T_n = T0 + (T_init - T0)(1 - dt/tau)^n, to rounding.
// This is the relaxation rate 1/tau of the documented time constant.
TEST(StripThermostat, RelaxesAtTheBerendsenRate) {
  const double mass = 0.09, target = 0.01125, dt = 0.0077, tau = 100 * dt;
  Fluid f = sheared_fluid(mass, 1.1 * target, 2);  // lambda stays inside the clamp
  pd::StripThermostat thermostat({5.0, tau, target, mass, 60.0});
  const double t0 = thermostat.measure(f.p, f.box);
  for (int n = 1; n <= 300; ++n) {
    thermostat.apply(f.p, f.box, dt);
    const double expected = target + (t0 - target) * std::pow(1 - dt / tau, n);
    ASSERT_NEAR(thermostat.measure(f.p, f.box), expected, 1e-12 * target) << "step " << n;
  }
  // After 3 tau the excess has decayed by e^-3 (5%): from 10% to 0.5%.
  EXPECT_NEAR(thermostat.measure(f.p, f.box) / target, 1.0, 0.006);
}

TEST(ThermalTemperature, RemovesTheFlowAndIsUnbiased) {
  // Many realisations of a strip with a strong flow and known T: the mean of the
  // estimator equals T within 3 standard errors (unbiased DOF correction).
  const double mass = 0.09, target = 0.02;
  double sum = 0.0;
  const int realisations = 40;
  for (int r = 0; r < realisations; ++r) {
    Fluid f = sheared_fluid(mass, target, 100 + static_cast<std::uint64_t>(r));
    sum += pd::thermal_temperature(f.p, f.box, f.box.length, 12, 60.0, mass);
  }
  // 3600 particles x 40 realisations: relative standard error sqrt(1/(3600*40)) = 0.26%,
  // plus the flow's variation within a bin of height 5 (0.3 x 5/60 x 4 ~ 0.1 velocity:
  // adds ~(0.1)^2/12 m/2 / T ~ 0.2%): 1% tolerance.
  EXPECT_NEAR(sum / realisations / target, 1.0, 0.01);
}

// The candidate selection (done at list rebuilds) finds exactly the strip particles of a
// full scan as long as no particle moved more than the margin: identical velocities.
TEST(StripThermostat, CandidateSelectionEqualsFullScan) {
  const double mass = 0.09, target = 0.01125;
  Fluid f = sheared_fluid(mass, 2 * target, 3);
  const auto x_at_selection = f.p.x;
  particles::Random rng(4);
  for (auto& x : f.p.x) x += rng.uniform(-0.49, 0.49);  // moves up to the margin 0.5 (seam too)
  Fluid g = f;
  pd::StripThermostat full({5.0, 0.77, target, mass, 60.0}), selected({5.0, 0.77, target, mass, 60.0});
  selected.select_candidates(g.p, x_at_selection, g.box, 0.5);
  for (int step = 0; step < 3; ++step) {
    full.apply(f.p, f.box, 0.0077);
    selected.apply(g.p, g.box, 0.0077);
  }
  EXPECT_EQ(f.p.vx, g.p.vx);
  EXPECT_EQ(f.p.vy, g.p.vy);
  EXPECT_EQ(full.last_lambda(), selected.last_lambda());
}
