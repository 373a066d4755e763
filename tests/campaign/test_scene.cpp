// Campaign scenes: defaults, the run plan (seeds, files, run scenes), and clear errors for
// bad scenes (file, key, value and allowed range named).
#include <suspension/campaign/campaign.hpp>
#include <suspension/campaign/extremes.hpp>
#include <suspension/campaign/mu0_from.hpp>
#include <suspension/campaign/scene.hpp>
#include <suspension/core/error.hpp>
#include <suspension/methods/pd/parameters.hpp>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace {

using namespace suspension;
using campaign::read_campaign_scene;

// The message of the InputError a scene raises ("" when it raises none).
std::string error_of(const std::string& text) {
  try {
    read_campaign_scene(text, "bad.yaml");
  } catch (const InputError& e) {
    return e.what();
  } catch (const Error& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "";
}

TEST(CampaignScene, DefaultsFollowThePaper) {
  const auto s = read_campaign_scene("fluid_particles: 4900\n", "tables/scenes/p.yaml");
  EXPECT_EQ(s.name, "p");
  ASSERT_EQ(s.methods.size(), 1u);
  EXPECT_EQ(s.methods[0], "pd");
  // c = 0, 0.05, ..., 0.6 (Fig. 3) and five realizations per c (§3).
  ASSERT_EQ(s.concentrations.size(), 13u);
  EXPECT_DOUBLE_EQ(s.concentrations.front(), 0.0);
  EXPECT_DOUBLE_EQ(s.concentrations[6], 0.3);
  EXPECT_DOUBLE_EQ(s.concentrations.back(), 0.6);
  EXPECT_EQ(s.realizations, 5);
  EXPECT_EQ(s.steps, 2000000);  // s_max of §3
  EXPECT_EQ(s.threads_per_run, 1);
  EXPECT_EQ(campaign::plan_runs(s).size(), 65u);
}

TEST(CampaignScene, PureFluidIsAlwaysMeasured) {
  const auto s = read_campaign_scene("fluid_particles: 900\nconcentrations: [0.3, 0.1]\n", "x.yaml");
  ASSERT_EQ(s.concentrations.size(), 3u);
  EXPECT_DOUBLE_EQ(s.concentrations[0], 0.0);
  EXPECT_DOUBLE_EQ(s.concentrations[1], 0.1);
  EXPECT_DOUBLE_EQ(s.concentrations[2], 0.3);
}

// mu0_from (issue 12): c = 0 comes from another campaign's runs, so it is not planned here, and
// listing it as well is a contradiction the scene refuses.
TEST(CampaignScene, Mu0FromPlansNoPureFluidRuns) {
  const auto s = read_campaign_scene("fluid_particles: 900\nconcentrations: [0.3, 0.1]\nrealizations: 3\n"
                                     "mu0_from: production\n",
                                     "x.yaml");
  EXPECT_EQ(s.mu0_from, "production");
  ASSERT_EQ(s.concentrations.size(), 2u);
  EXPECT_DOUBLE_EQ(s.concentrations[0], 0.1);
  const auto runs = campaign::plan_runs(s);
  EXPECT_EQ(runs.size(), 6u);  // 2 c x 3 realizations, no c = 0
  for (const auto& r : runs) EXPECT_GT(r.concentration, 0.0) << r.label;
  // The runs it borrows instead: this campaign's own c = 0 runs, seeds by run_seed, r1..r3.
  const auto borrowed = campaign::borrowed_runs(s);
  ASSERT_EQ(borrowed.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(borrowed[k].file, "pd-c0.000-r" + std::to_string(k + 1) + ".h5");
    EXPECT_EQ(borrowed[k].seed, campaign::run_seed(s.seed, 0.0, k + 1));
    EXPECT_EQ(YAML::Load(borrowed[k].scene.text)["concentration"].as<double>(), 0.0);
  }
  // Without concentrations, the default list without 0.
  const auto d = read_campaign_scene("fluid_particles: 900\nmu0_from: production\n", "x.yaml");
  ASSERT_EQ(d.concentrations.size(), 12u);
  EXPECT_DOUBLE_EQ(d.concentrations.front(), 0.05);
  // Without mu0_from nothing is borrowed.
  EXPECT_TRUE(campaign::borrowed_runs(read_campaign_scene("fluid_particles: 900\n", "x.yaml")).empty());
}

TEST(CampaignScene, Mu0FromWithZeroListedIsRefused) {
  const auto m = error_of("fluid_particles: 900\nconcentrations: [0, 0.2]\nmu0_from: production\n");
  EXPECT_NE(m.find("bad.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("'concentrations'"), std::string::npos) << m;
  EXPECT_NE(m.find("mu0_from: production"), std::string::npos) << m;
  EXPECT_NE(m.find("(0, 0.7]"), std::string::npos) << m;
  // Not a campaign name, or this campaign itself.
  EXPECT_NE(error_of("fluid_particles: 900\nmu0_from: ../x\n").find("'mu0_from'"), std::string::npos);
  const auto self = error_of("name: p\nfluid_particles: 900\nmu0_from: p\n");
  EXPECT_NE(self.find("is this campaign itself"), std::string::npos) << self;
  // A scene of extreme cases runs its own references: the key does not apply there.
  EXPECT_THROW(campaign::read_extreme_scene("fluid_particles: 900\nmu0_from: p\n"
                                            "cases: [{name: a, concentration: 0.1}]\n",
                                            "e.yaml"),
               InputError);
}

// The comparison of a borrowed run's stored scene with this campaign's c = 0 run: key by key,
// into nested maps, numbers by value, the ignored top-level keys left out.
TEST(CampaignScene, RunSceneDifferenceNamesTheFirstDifferingKey) {
  const std::vector<std::string> none;
  const auto& disc = campaign::disc_only_run_keys();
  EXPECT_EQ(campaign::run_scene_difference("a: 1\nb: {c: 2}\n", "b: {c: 2.0}\na: 1\n", none), "");
  EXPECT_EQ(campaign::run_scene_difference("a: 1\nb: {c: 2}\n", "a: 1\nb: {c: 3}\n", none), "b.c: 2 against 3");
  EXPECT_EQ(campaign::run_scene_difference("a: 1\n", "a: 1\nbody_force: 2\n", none), "body_force: (absent) against 2");
  EXPECT_EQ(campaign::run_scene_difference("placement: packed\nring_offset: 0\n",
                                           "placement: lattice\nring_offset: -0.5\n", disc),
            "");
  EXPECT_EQ(campaign::run_scene_difference("placement: packed\nsample_interval: 100\n",
                                           "placement: lattice\nsample_interval: 50\n", disc),
            "sample_interval: 100 against 50");
  // Only the top level is ignored: a nested key of that name is a method's own (compared).
  EXPECT_EQ(campaign::run_scene_difference("thermostat: {placement: 1}\n", "thermostat: {placement: 2}\n", disc),
            "thermostat.placement: 1 against 2");
  // The fluid's keys are not in the list.
  for (const char* fluid : {"body_force", "sample_interval", "time_step", "thermostat", "seed", "steps",
                            "fluid_particles", "threads", "lattice_spacing", "fill_voids"}) {
    EXPECT_EQ(std::count(disc.begin(), disc.end(), fluid), 0) << fluid;
  }
}

TEST(CampaignScene, StepsPerMethodOverrideStepsForThatMethodOnly) {
  // SPH's time step is twice PD's: the same model time takes half the steps.
  const auto s = read_campaign_scene(
      "methods: [pd, sph]\nfluid_particles: 900\nconcentrations: [0, 0.2]\nrealizations: 1\n"
      "steps: 6000\nsteps_per_method: {sph: 3000}\n",
      "t.yaml");
  EXPECT_EQ(s.steps_of("pd"), 6000);
  EXPECT_EQ(s.steps_of("sph"), 3000);
  EXPECT_EQ(s.steps_text(), "pd 6000, sph 3000 steps per run");
  for (const auto& r : campaign::plan_runs(s)) {
    EXPECT_EQ(YAML::Load(r.scene.text)["steps"].as<int>(), r.method == "sph" ? 3000 : 6000) << r.label;
  }
  // min_steps is checked against the fewest steps of any method.
  EXPECT_THROW(read_campaign_scene("methods: [pd, sph]\nfluid_particles: 900\nsteps: 6000\n"
                                   "steps_per_method: {sph: 3000}\ntarget_error: 0.01\nmin_steps: 4000\n",
                                   "t.yaml"),
               InputError);
}

TEST(CampaignScene, PlanGivesEveryRunItsOwnSeedFileAndScene) {
  const auto s = read_campaign_scene(R"(
name: t
methods: [pd, sph]
fluid_particles: 900
concentrations: [0, 0.2, 0.4]
realizations: 3
seed: 7
steps: 5000
threads_per_run: 2
base: {thermostat: {time_constant: 2}, radius_over_length: 0.1}
per_method: {pd: {thermostat: {strip_width: 4}}, sph: {radius_over_length: 0.12}}
)",
                                     "t.yaml");
  const auto runs = campaign::plan_runs(s);
  ASSERT_EQ(runs.size(), 2u * 3u * 3u);
  std::set<std::string> files;
  std::set<std::pair<std::string, std::uint64_t>> seeds;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& r = runs[i];
    EXPECT_EQ(r.index, i);
    files.insert(r.file);
    seeds.insert({r.method, r.seed});
    EXPECT_EQ(r.seed, campaign::run_seed(7, r.concentration, r.realization));
    const YAML::Node scene = YAML::Load(r.scene.text);
    EXPECT_EQ(scene["method"].as<std::string>(), r.method);
    EXPECT_EQ(scene["fluid_particles"].as<int>(), 900);
    EXPECT_DOUBLE_EQ(scene["concentration"].as<double>(), r.concentration);
    EXPECT_EQ(scene["seed"].as<std::uint64_t>(), r.seed);
    EXPECT_EQ(scene["steps"].as<int>(), 5000);
    EXPECT_EQ(scene["threads"].as<int>(), 2);
    EXPECT_FALSE(scene["output"]);
    // The same run, typed (issue 13: read once, here; the pool and the driver get this).
    // The SPH runs cannot be read: `base` gives both methods a thermostat map, and SPH has
    // no thermostat key. The plan keeps the error for the run to fail with when it starts
    // (as before the typed plan), named by campaign file, run and key.
    if (r.method == "sph") {
      ASSERT_TRUE(r.scene_error) << r.label;
      try {
        std::rethrow_exception(r.scene_error);
      } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "t.yaml [run " + r.label + "]");
        EXPECT_EQ(e.key(), "thermostat");
      }
    } else {
      ASSERT_FALSE(r.scene_error) << r.label;
      EXPECT_EQ(r.scene.options.method, r.method);
      EXPECT_EQ(r.scene.options.seed, r.seed);
      EXPECT_EQ(r.scene.options.steps, 5000);
      EXPECT_EQ(r.scene.options.threads, 2);
      EXPECT_EQ(r.scene.method.method, r.method);
      EXPECT_EQ(r.scene.file, "t.yaml [run " + r.label + "]");
      const auto& p = *static_cast<const pd::Parameters*>(r.scene.method.value.get());
      EXPECT_DOUBLE_EQ(p.time_constant, 2.0);
      EXPECT_DOUBLE_EQ(p.strip_width, 4.0);
      EXPECT_DOUBLE_EQ(p.radius_over_length, 0.1);
      EXPECT_DOUBLE_EQ(p.concentration, r.concentration);
    }
    // base merged with the method's own keys (deep: the thermostat map keeps both keys)
    if (r.method == "pd") {
      EXPECT_DOUBLE_EQ(scene["thermostat"]["time_constant"].as<double>(), 2.0);
      EXPECT_DOUBLE_EQ(scene["thermostat"]["strip_width"].as<double>(), 4.0);
      EXPECT_DOUBLE_EQ(scene["radius_over_length"].as<double>(), 0.1);
    } else {
      EXPECT_DOUBLE_EQ(scene["radius_over_length"].as<double>(), 0.12);
      EXPECT_FALSE(scene["thermostat"]["strip_width"]);
    }
  }
  EXPECT_EQ(files.size(), runs.size());
  EXPECT_EQ(seeds.size(), runs.size());
  // Realization-major: all of realization 1 first.
  EXPECT_EQ(runs[0].realization, 1);
  EXPECT_EQ(runs[5].realization, 1);
  EXPECT_EQ(runs[6].realization, 2);
  EXPECT_EQ(runs[0].file, "pd-c0.000-r1.h5");
  EXPECT_EQ(runs[1].file, "sph-c0.000-r1.h5");
}

TEST(CampaignScene, SeedsDependOnTheConcentrationNotItsPosition) {
  // Adding a concentration keeps the runs already made (same seed, same file, same scene).
  const auto a = campaign::plan_runs(read_campaign_scene("fluid_particles: 900\nconcentrations: [0, 0.3]\n", "a.yaml"));
  const auto b =
      campaign::plan_runs(read_campaign_scene("fluid_particles: 900\nconcentrations: [0, 0.1, 0.3]\n", "a.yaml"));
  for (const auto& ra : a) {
    bool found = false;
    for (const auto& rb : b) {
      if (rb.file == ra.file) {
        found = true;
        EXPECT_EQ(rb.seed, ra.seed);
        EXPECT_EQ(rb.scene.text, ra.scene.text);
      }
    }
    EXPECT_TRUE(found) << ra.file;
  }
}

TEST(CampaignScene, TargetErrorGoesIntoEveryRun) {
  const auto s =
      read_campaign_scene("fluid_particles: 900\nsteps: 100000\ntarget_error: 0.02\nmin_steps: 5000\n", "x.yaml");
  const YAML::Node scene = YAML::Load(campaign::plan_runs(s).front().scene.text);
  EXPECT_DOUBLE_EQ(scene["target_error"].as<double>(), 0.02);
  EXPECT_EQ(scene["min_steps"].as<int>(), 5000);
  EXPECT_EQ(scene["steps"].as<int>(), 100000);
}

TEST(CampaignScene, BadScenesGiveClearErrors) {
  struct Case {
    const char* text;
    const char* must_contain[3];
  };
  const Case cases[] = {
      {"concentrations: [0, 0.2]\n", {"fluid_particles", "is required", "bad.yaml"}},
      {"fluid_particles: 900\nconcentrations: [0, 0.8]\n", {"concentrations[1]", "0.8", "[0, 0.7]"}},
      {"fluid_particles: 900\nmethods: [pd, lbm]\n", {"methods", "lbm", "pd | sph | both"}},
      {"fluid_particles: 900\nrealisations: 5\n", {"realisations", "unknown key", "realizations"}},
      {"fluid_particles: 900\nrealizations: 0\n", {"realizations", "0", "[1, 100]"}},
      {"fluid_particles: 900\nbase: {seed: 3}\n", {"base.seed", "set by the campaign", "'seed'"}},
      {"fluid_particles: 900\nbase: {threads: 2}\n", {"base.threads", "set by the campaign", "threads_per_run"}},
      {"fluid_particles: 900\nbase: 3\n", {"base", "a map", "bad.yaml"}},
      {"fluid_particles: 900\nper_method: {sph: {a: 1}}\n", {"per_method.sph", "not a method of this campaign", "one of"}},
      {"fluid_particles: 900\nsteps: 100\nmin_steps: 200\n", {"min_steps", "200", "larger than steps"}},
      {"fluid_particles: 900\nsteps_per_method: {sph: 100}\n", {"steps_per_method.sph", "not a method of this campaign", "one of"}},
      {"fluid_particles: 900\nsteps_per_method: {pd: 0}\n", {"steps_per_method.pd", "'0'", "[1, "}},
      {"fluid_particles: 900\nconcentrations: [0.1, 0.1004]\n", {"concentrations", "0.001 apart", "too close"}},
      {"fluid_particles: 900\nfit: {models: [maron-pierce, carreau]}\n", {"fit.models", "carreau", "maron-pierce"}},
      {"fluid_particles: 900\nfit: {criterion: r2}\n", {"fit.criterion", "r2", "aicc | aic | bic"}},
      {"fluid_particles: 900\nname: a/b\n", {"name", "a/b", "without '/'"}},
      {"fluid_particles: 900\ntarget_error: 1.5\n", {"target_error", "1.5", "[0, 1)"}},
  };
  for (const auto& c : cases) {
    const std::string message = error_of(c.text);
    ASSERT_FALSE(message.empty()) << "no error for:\n" << c.text;
    for (const char* part : c.must_contain) {
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' missing in: " << message;
    }
  }
}

TEST(ExtremeScene, CasesAndSharedReferences) {
  const auto s = campaign::read_extreme_scene(R"(
name: ext
fluid_particles: 900
steps: 1000
base: {radius_over_length: 0.15}
cases:
  - {name: jam, concentration: 0.6, what: near jamming}
  - {name: heavy, concentration: 0.3, keys: {density_ratio: 10}}
  - {name: fast, concentration: 0.3, keys: {body_force: 2.58e-4}}
)",
                                              "ext.yaml");
  ASSERT_EQ(s.cases.size(), 3u);
  EXPECT_TRUE(campaign::is_extreme_scene(s.common.text));
  const auto plan = campaign::plan_extremes(s);
  // Every case here has its own reference: each case's keys go into its pure-fluid run
  // too (density_ratio 10 and 10x g make different scenes), so 3 cases + 3 references.
  EXPECT_EQ(plan.runs.size(), 6u);
  ASSERT_EQ(plan.case_run.size(), 3u);
  ASSERT_EQ(plan.reference_run.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const YAML::Node ref = YAML::Load(plan.runs[plan.reference_run[k]].scene.text);
    EXPECT_DOUBLE_EQ(ref["concentration"].as<double>(), 0.0);
    const YAML::Node run = YAML::Load(plan.runs[plan.case_run[k]].scene.text);
    EXPECT_DOUBLE_EQ(run["concentration"].as<double>(), s.cases[k].concentration);
    EXPECT_DOUBLE_EQ(run["radius_over_length"].as<double>(), 0.15);
  }
  EXPECT_DOUBLE_EQ(YAML::Load(plan.runs[plan.case_run[2]].scene.text)["body_force"].as<double>(), 2.58e-4);
  EXPECT_DOUBLE_EQ(YAML::Load(plan.runs[plan.reference_run[2]].scene.text)["body_force"].as<double>(), 2.58e-4);

  // Two cases with the same keys share one reference run.
  const auto t = campaign::read_extreme_scene(R"(
name: ext2
fluid_particles: 900
steps: 1000
cases:
  - {name: a, concentration: 0.6}
  - {name: b, concentration: 0.5}
)",
                                              "ext2.yaml");
  const auto p2 = campaign::plan_extremes(t);
  EXPECT_EQ(p2.runs.size(), 3u);
  EXPECT_EQ(p2.reference_run[0], p2.reference_run[1]);

  // A case with its own N and steps: its run and its reference take them; it shares no
  // reference with the cases at the scene's N.
  const auto u = campaign::read_extreme_scene(R"(
name: ext3
fluid_particles: 900
steps: 1000
cases:
  - {name: a, concentration: 0.6}
  - {name: big, concentration: 0.6, fluid_particles: 1600, steps: 3000}
)",
                                              "ext3.yaml");
  const auto p3 = campaign::plan_extremes(u);
  EXPECT_EQ(p3.runs.size(), 4u);
  EXPECT_NE(p3.reference_run[0], p3.reference_run[1]);
  for (std::size_t run : {p3.case_run[1], p3.reference_run[1]}) {
    const YAML::Node scene = YAML::Load(p3.runs[run].scene.text);
    EXPECT_EQ(scene["fluid_particles"].as<int>(), 1600);
    EXPECT_EQ(scene["steps"].as<int>(), 3000);
  }
  EXPECT_EQ(YAML::Load(p3.runs[p3.case_run[0]].scene.text)["fluid_particles"].as<int>(), 900);

  try {
    campaign::read_extreme_scene("fluid_particles: 900\ncases:\n  - {name: a}\n", "e.yaml");
    FAIL() << "no error for a case without concentration";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cases[0].concentration"), std::string::npos) << e.what();
  }
}

}  // namespace

namespace {

// The campaign scenes shipped in tables/scenes all read without error, and the embedded demo scene
// is the same as its shipped copy.
TEST(ShippedScenes, AllReadAndTheDemoCopyIsTheEmbeddedScene) {
  const std::filesystem::path dir = std::filesystem::path(SUSPENSION_SOURCE_DIR) / "tables" / "scenes";
  ASSERT_TRUE(std::filesystem::exists(dir)) << dir;
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    const YAML::Node top = YAML::Load(text.str());
    if (top.IsMap() && top["method"]) {
      // A run scene (`suspension run`): validated by the run tests of its method; here
      // only that it names one.
      const auto m = top["method"].as<std::string>();
      EXPECT_TRUE(m == "pd" || m == "sph") << entry.path() << ": method " << m;
    } else if (suspension::campaign::is_extreme_scene(text.str())) {
      EXPECT_NO_THROW(suspension::campaign::load_extreme_scene(entry.path())) << entry.path();
    } else {
      EXPECT_NO_THROW(suspension::campaign::load_campaign_scene(entry.path())) << entry.path();
    }
    ++scenes;
  }
  EXPECT_GE(scenes, 4);
  std::ifstream demo(dir / "demo-campaign.yaml");
  std::stringstream text;
  text << demo.rdbuf();
  EXPECT_EQ(text.str(), suspension::campaign::demo_campaign_scene());
}

}  // namespace
