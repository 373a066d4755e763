// The campaign's scene keys, each described once (engine/parameter_table.hpp): the reading
// (scene.cpp), the /campaign attributes of NAME.h5 (products.cpp) and the README table
// (src/campaign/README.md "The campaign scene", generated and checked by
// tests/channel/test_parameter_tables.cpp) come from these two tables. The keys that take a
// list or a map (`structured`) are read by scene.cpp's own code; their rows here give the
// README text.
#include <suspension/campaign/scene.hpp>

#include <limits>

namespace suspension::campaign {

const std::vector<engine::Parameter<CampaignScene>>& scene_parameters() {
  using S = CampaignScene;
  using namespace engine;
  constexpr auto max_int = std::numeric_limits<std::int64_t>::max();
  static const std::vector<Parameter<S>> table = {
      text<S, &S::name>("name", "name", {},
                        "products `NAME.h5`, `NAME.csv`, `NAME-closure.yaml`, `NAME.png`; runs in `NAME.runs/`")
          .with_default_text("file stem")
          .with_allowed_text("a file name without '/', blanks or a leading '.'"),
      structured<S>("methods", "`[pd]`", "a list of `pd`, `sph`, or `both`", "methods",
                    "the methods of every run (SPH only when built: `if(TARGET suspension_sph)` and its "
                    "`register.hpp`); the attribute: the names joined by ','"),
      integer<S, &S::fluid_particles>("fluid_particles", "fluid_particles", 100, 100'000'000,
                                      "the resolution N of every run")
          .with_units("particles (N of every run; eq. 8 scales a, m, f, g to it)")
          .as_required(),
      structured<S>("concentrations", "0, 0.05, ..., 0.6", "numbers in [0, 0.7], at least 0.001 apart",
                    "concentrations",
                    "area fractions c = pi R^2 N_p / L^2; **0 is always added** (mu0 at the same N), unless "
                    "`mu0_from` (then 0 may not be listed; the default drops it); also written: "
                    "concentrations_units"),
      text<S, &S::mu0_from>("mu0_from", "mu0_from", {},
                            "mu0 (the c = 0 row) from another campaign's c = 0 runs "
                            "(`NAME.runs/<method>-c0.000-rK.h5`, K = 1 ... realizations) instead of running c = 0 "
                            "again: the same runs by seed when the pure-fluid set-up is the same, which is checked "
                            "(README \"mu0 from another campaign\"); the table says where mu0 came from")
          .with_allowed_text("the name of another campaign in `output_directory`"),
      integer<S, &S::realizations>("realizations", "realizations", 1, 100,
                                   "placements per concentration (§3: five)"),
      integer<S, &S::seed>("seed", "seed", 0, max_int / 2,
                           "first seed; run seed = seed + (r - 1) + 100 round(1000 c) (also written: seed_rule)"),
      integer<S, &S::steps>("steps", "steps", 1, max_int,
                            "steps per run (§3: s_max = 2e6); the cap when `target_error` > 0")
          .with_units("steps per run (the cap when target_error > 0)")
          .with_allowed_text("integer >= 1"),
      structured<S>("steps_per_method", "{}", "`{method: steps}`, steps >= 1", "steps_<method>",
                    "steps per run of one method, overriding `steps` (SPH's dt = 0.02 t* is twice PD's, so the "
                    "same model time takes half the steps)"),
      number<S, &S::target_error>("target_error", "target_error", "1 (relative standard error of mu_s per run; 0 = off)",
                                  yaml::Range{0.0, 1.0, false, true},
                                  "relative standard error of mu_s at which a run stops (channel driver)"),
      integer<S, &S::min_steps>("min_steps", "min_steps", 0, max_int,
                                "steps: with `target_error`, a run never stops before")
          .with_allowed_text("integer in [0, steps]"),
      integer<S, &S::max_steps>("max_steps", "max_steps", 0, max_int,
                                "a finished run that is not accepted is continued from its final checkpoint, "
                                "automatically, up to this last step (issue 12); 0: no continuation")
          .with_units("steps (continuation cap of runs not accepted; 0 = none)")
          .with_allowed_text("0, or an integer >= steps"),
      number<S, &S::min_window>("min_window_correlation_times", "min_window_correlation_times",
                                "tau_int of v_av (acceptance)", yaml::closed(0.0, 1e6),
                                "acceptance needs a steady window at least this long"),
      flag<S, &S::require_steady>("require_steady_state", "require_steady_state",
                                  "acceptance needs `steady_state_reliable` (false only for demos and toy tests)"),
      integer<S, &S::threads_per_run>("threads_per_run", "threads_per_run", 1, 4096,
                                      "OpenMP threads of every run (part of the run: see \"Reproducibility\")"),
      number<S, &S::checkpoint_interval>("checkpoint_interval", "checkpoint_interval", "s (wall clock)",
                                         yaml::positive(), "wall seconds between checkpoints of each run"),
      flag<S, &S::run_plots>("run_plots", "", "per-run PNGs (series, profile, particles)"),
      text<S, &S::output_directory>("output_directory", "", {},
                                    "where the products go, relative to the scene file's folder (`-o` overrides)")
          .with_default_text("`.`"),
      structured<S>("base", "{}", "a map of run keys, not those the campaign owns", "base",
                    "run keys for every run (any method key: `thermostat`, `radius_over_length`, `time_step`, "
                    "`sample_interval`, ...); the attribute: the map as YAML text"),
      structured<S>("per_method", "{}", "`{pd: {...}, sph: {...}}`", "per_method_<method>",
                    "keys for one method, deep-merged over `base`"),
  };
  return table;
}

const std::vector<engine::Parameter<FitSettings>>& fit_parameters() {
  using F = FitSettings;
  using namespace engine;
  constexpr auto max_int = std::numeric_limits<std::int64_t>::max();
  static const std::vector<Parameter<F>> table = {
      structured<F>("fit.models", "all five", "a list of einstein, mooney, maron-pierce, krieger-dougherty, eilers",
                    "fit_models", "the closures fitted to the table (closure/fit.hpp)"),
      text<F, &F::criterion>("fit.criterion", "fit_criterion", {"aicc", "aic", "bic"}, "the ranking of the fits"),
      integer<F, &F::bootstrap_samples>("fit.bootstrap_samples", "fit_bootstrap_samples", 0, 100'000,
                                        "parametric bootstrap of the 95 % intervals"),
      number<F, &F::max_concentration>("fit.max_concentration", "fit_max_concentration", "",
                                       yaml::Range{0.0, 1.0, true, false},
                                       "fit only c <= this (e.g. to leave out lattice points whose gaps are a "
                                       "single fluid layer at modest N); the table and Fig. 3 keep every c"),
      structured<F>("fit.closure_from", "`all`", "`all` or one of the campaign's methods", "",
                    "the fit set `NAME-closure.yaml` comes from: `all` (every method's points together, as the "
                    "paper's Fig. 3) or one method (e.g. `pd` when the methods disagree); its mu0 is that "
                    "method's. Every set's fits stay in `NAME.h5` and `NAME-fits.txt`"),
      flag<F, &F::scale_errors>("fit.scale_errors", "fit_scale_errors", "covariance x chi^2/dof"),
      integer<F, &F::seed>("fit.seed", "fit_seed", 0, max_int, "of the bootstrap").with_allowed_text("integer >= 0"),
      text<F, &F::concentration_axis>("fit.concentration_axis", "", {"effective", "nominal"},
                                      "the fits' c: effective (c_eff from the measured hydrodynamic radius) or "
                                      "nominal (N_p pi R^2/L^2), README \"The table\""),
      structured<F>("fit.systematics", "{}", "`{kind: [campaign, ...]}`; kind: lower-case letters, digits, `_`", "",
                    "other campaigns of the same system whose difference from this one is a systematic of the "
                    "budget (below)"),
      structured<F>("fit.comparisons", "{}", "the same form", "", "compared and reported, not in the budget"),
  };
  return table;
}

}  // namespace suspension::campaign
