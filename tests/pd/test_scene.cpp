// The PD scene keys: defaults, errors naming file/key/value/range, and the factory
// registered as "pd" with the channel driver.
#include <suspension/engine/simulation.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/yaml_reader.hpp>
#include <suspension/methods/pd/particle_dynamics.hpp>
#include <suspension/methods/pd/register.hpp>

#include <gtest/gtest.h>

using namespace suspension;

namespace {
pd::Parameters read(const std::string& text) {
  auto scene = yaml::Reader::load_string(text, "scene.yaml");
  channel::CommonOptions options;
  options.seed = 11;
  options.threads = 2;
  auto p = pd::parameters_from_scene(scene, options);
  scene.accept("method");
  scene.finish();
  return p;
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PdScene, DefaultsAreThePapersValues) {
  const auto p = read("method: pd\n");
  EXPECT_EQ(p.fluid_particles, 40000);
  EXPECT_EQ(p.concentration, 0.0);
  EXPECT_EQ(p.radius_over_length, 0.05);
  EXPECT_EQ(p.density_ratio, 2.0);
  EXPECT_EQ(p.time_step_ratio, 0.01);
  EXPECT_EQ(p.cutoff_ratio, 2.1);
  EXPECT_EQ(p.lattice_ratio, 0.98);
  EXPECT_EQ(p.random_velocity, 0.14);
  EXPECT_EQ(p.body_force_ratio, 2.58e-5);
  EXPECT_EQ(p.temperature, 0.125);
  EXPECT_EQ(p.strip_width, 5.0);
  EXPECT_TRUE(p.thermostat_on);
  EXPECT_EQ(p.seed, 11u);
  EXPECT_EQ(p.threads, 2);
}

TEST(PdScene, ReadsTheIssueKeys) {
  const auto p = read(
      "method: pd\nfluid_particles: 10000\nconcentration: 0.3\nradius_over_length: 0.04\n"
      "density_ratio: 2.5\nplacement: lattice\nthermostat: {strip_width: 4, time_constant: 2}\n");
  EXPECT_EQ(p.fluid_particles, 10000);
  EXPECT_EQ(p.concentration, 0.3);
  EXPECT_EQ(p.radius_over_length, 0.04);
  EXPECT_EQ(p.density_ratio, 2.5);
  EXPECT_EQ(p.placement, rigid::Placement::lattice);
  EXPECT_EQ(p.strip_width, 4.0);
  EXPECT_EQ(p.time_constant, 2.0);
}

TEST(PdScene, BadValuesNameKeyValueAndRange) {
  std::string e = error_of("concentration: 0.8\n");
  EXPECT_NE(e.find("scene.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("concentration"), std::string::npos) << e;
  EXPECT_NE(e.find("0.8"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 0.7]"), std::string::npos) << e;
  e = error_of("placement: hexagonal\n");
  EXPECT_NE(e.find("placement"), std::string::npos) << e;
  EXPECT_NE(e.find("random"), std::string::npos) << e;
  e = error_of("thermostat: {strip_width: 5, tau: 1}\n");  // unknown key in the thermostat map
  EXPECT_NE(e.find("tau"), std::string::npos) << e;
  e = error_of("concentration: zero\n");  // wrong type
  EXPECT_NE(e.find("concentration"), std::string::npos) << e;
  e = error_of("thermostat: {time_constant: -1}\n");
  EXPECT_NE(e.find("thermostat.time_constant"), std::string::npos) << e;
  e = error_of("fluid_particles: 10000\nthermostat: {strip_width: 500}\n");
  EXPECT_NE(e.find("strip_width"), std::string::npos) << e;
  EXPECT_THROW(read("concentraton: 0.1\n"), InputError);  // a typo is an unknown key
  // ring_offset: the outer ring R + ring_offset a must exceed 2a (R = 4.9 a at N = 1e4).
  e = error_of("fluid_particles: 10000\nconcentration: 0.1\nring_offset: -3\n");
  EXPECT_NE(e.find("ring_offset"), std::string::npos) << e;
  EXPECT_NE(e.find("-3"), std::string::npos) << e;
  EXPECT_NE(e.find("(-2.9, 2]"), std::string::npos) << e;
  e = error_of("ring_offset: 2.5\n");
  EXPECT_NE(e.find("ring_offset"), std::string::npos) << e;
  EXPECT_EQ(read("ring_offset: -0.5\n").ring_offset, -0.5);
  EXPECT_EQ(read("placement: packed\n").placement, rigid::Placement::packed);
}

TEST(PdScene, FactoryBuildsPdAndReportsUnplaceableDiscs) {
  pd::register_method();
  const auto methods = channel::registered_methods();
  EXPECT_NE(std::find(methods.begin(), methods.end(), "pd"), methods.end());
  channel::CommonOptions options;
  auto scene = yaml::Reader::load_string("method: pd\nfluid_particles: 3600\nconcentration: 0.2\n", "scene.yaml");
  auto sim = channel::make_simulation("pd", scene, options);
  ASSERT_TRUE(sim);
  EXPECT_EQ(sim->method(), "pd");
  EXPECT_EQ(sim->constants().discs, 25);  // round(0.2 x 400 / pi)
  EXPECT_NEAR(sim->time_step(), 0.01 * sim->constants().time_unit, 1e-15);
  // c = 0.7 needs 89 discs: neither a 10 x 10 square lattice nor random addition fits.
  auto bad = yaml::Reader::load_string("method: pd\nfluid_particles: 3600\nconcentration: 0.7\n", "bad.yaml");
  try {
    channel::make_simulation("pd", bad, options);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "concentration");
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos);
  }
}
