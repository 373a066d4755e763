// The SPH scene keys, described once (parameter_table.hpp). To add a key: a member with its
// default in sph::Parameters, one entry here (a check that needs several keys goes to
// scene.cpp), and the README table regenerated (SUSPENSION_UPDATE_README=1
// build/bin/parameter_table_tests; src/methods/sph/README.md).
#include <suspension/engine/channel_parameters.hpp>
#include <suspension/methods/sph/parameter_table.hpp>

namespace suspension::sph {

const std::vector<engine::Parameter<Parameters>>& parameter_table() {
  using engine::choice;
  using engine::flag;
  using engine::integer;
  using engine::number;
  using yaml::non_negative;
  using yaml::positive;
  using P = Parameters;
  static const auto table = engine::channel_parameters_and<P>({
      number<P, &P::time_step_ratio>("time_step", "time_step_ratio", "t*", {0.0, 0.5, true, false},
                                     "dt / t* (§3: 0.02; README \"Stability\")"),
      number<P, &P::cutoff_ratio>("cutoff", "cutoff_ratio", "1 (a_cut / a)", {1.5, 5.0, false, false},
                                  "a_cut / a: the support of the Lucy kernel and the cut-off of (6) (§3: 2.5)"),
      // 0 in the struct means "the kernel's cutoff"; the scene always sets it (default: cutoff).
      number<P, &P::disc_fluid_cutoff>("disc_fluid.cutoff", "disc_fluid_cutoff_ratio",
                                       "1 (a_cut / a of eq. 6 between ring and fluid/wall particles; 1 = repulsive "
                                       "branch only)",
                                       yaml::closed(1.0, 5.0),
                                       "a_cut / a of (6) between ring and fluid/wall particles; 1: only the "
                                       "repulsive branch r < a (README \"Disc-fluid coupling\")")
          .with_value([](const P& p) { return p.disc_fluid_cutoff > 0.0 ? p.disc_fluid_cutoff : p.cutoff_ratio; })
          .with_range_of([](const P& p) { return yaml::closed(1.0, p.cutoff_ratio); })
          .with_default_text("= cutoff")
          .with_allowed_text("1, or (1.12, cutoff]"),
      number<P, &P::alpha>("alpha", "viscosity_alpha", "1", {0.0, 10.0, true, false},
                           "alpha of the viscosity (9): mu_i = (alpha / 8 + beta) a_cut v_s rho_i"),
      number<P, &P::beta>("beta", "viscosity_beta", "a_cut v_s (added kinematic viscosity; 0 = literal eq. 9)",
                          yaml::closed(0.0, 10.0), "beta / (a_cut v_s) added to (9) (README: why; 0: the literal (9))"),
      number<P, &P::epsilon>("epsilon", "viscosity_epsilon", "1 (times a^2)", {0.0, 1.0, false, false},
                             "the regulariser eps of S_ij (times a^2)"),
      number<P, &P::stiffness>("stiffness", "eos_stiffness", "1 (B / (rho0 v_s^2))", {0.0, 10.0, true, false},
                               "B / (rho0 v_s^2) of the Tait equation (§3: 1/7)")
          .with_default_text("1/7"),
      integer<P, &P::gamma>("gamma", "eos_gamma", 1, 15, "the Tait exponent (§3: 7)"),
      choice<P, &P::extrapolate_velocity>("viscous_velocity", "viscous_velocity", {"half_step", "extrapolated"},
                                          "velocity in S_ij at t + dt: v(t + dt/2), or its extrapolation by (F/m + "
                                          "g) dt/2 (README \"Stability\")"),
      choice<P, &P::solid_boundary>("solid_boundary", "solid_boundary", {"paper", "no-slip"},
                                    "how the fluid meets walls and discs: the paper's model (walls by extrapolated "
                                    "pressure and mirrored velocity, discs by eq. 6), or SPH boundary particles "
                                    "(Adami, Hu & Adams 2012; no eq. 6 fluid-solid; README \"Solid boundary: "
                                    "no-slip\")"),
      choice<P, &P::fluid_start>("fluid_start", "fluid_start", {"lattice", "random"},
                                 "the fluid particles' start: the square lattice of §2, or that lattice melted by "
                                 "hard-disc Monte Carlo at diameter 0.8 a0 (a disordered state of the same count and "
                                 "density; concentration 0 only; README \"Disordered start\"), then the equilibration"),
      flag<P, &P::fixed_discs>("fixed_discs", "fixed_discs",
                               "hold every disc at its placed centre and angle (velocity and spin 0) and record "
                               "the force and torque on it (result: /checkpoint/simulation/fixed_discs; README "
                               "\"Fixed discs\")"),
      number<P, &P::fluid_exclusion>("fluid_exclusion", "fluid_exclusion", "a", {0.5, 3.0, false, false},
                                     "with fill_voids false: lattice sites within R_r + this of a disc centre go"),
      flag<P, &P::fill_voids>("fill_voids", "fill_voids",
                              "fill the free space around the discs with fluid at rho0 (fluid_filling.hpp); "
                              "false: plain removal"),
      number<P, &P::core_force>("core.force", "core_force_ratio", "f", non_negative(),
                                "f_core / f of the core potential (README: weaker cores let pairs merge)"),
      number<P, &P::core_cutoff>("core.cutoff", "core_cutoff_ratio", "a", {0.0, 2.5, true, false}, "a_core / a"),
      choice<P, &P::wall_velocity>("walls.velocity", "wall_velocity", {"mirror", "rest"},
                                   "wall velocity in S_ij: mirrored (Morris et al. 1997, no-slip), or at rest (the "
                                   "paper's literal walls)"),
      number<P, &P::mirror_limit>("walls.mirror_limit", "wall_mirror_limit", "1", {1.0, 100.0, false, false},
                                  "cap of Morris' beta (README: 4 is unstable at c = 0.6)"),
      flag<P, &P::equilibrate>("equilibration.enabled", "equilibrate", "run the equilibration of §2.2 first"),
      number<P, &P::compression>("equilibration.compression", "equilibration_compression", "rho0",
                                 {0.5, 1.0, false, false}, "rho_ref / rho0 at the start of the equilibration"),
      number<P, &P::target_pressure>("equilibration.target_pressure", "equilibration_target_pressure", "K",
                                     {0.0, 0.5, true, false}, "the mean pressure at which rho_ref stops rising"),
      number<P, &P::hold>("equilibration.hold", "equilibration_hold", "L/v_s", non_negative(),
                          "time rho_ref is held at the compression"),
      number<P, &P::ramp>("equilibration.ramp", "equilibration_ramp", "L/v_s", positive(),
                          "time the rising rho_ref would take to reach rho0"),
      number<P, &P::settle>("equilibration.settle", "equilibration_settle", "L/v_s", non_negative(),
                            "time held after the target pressure is reached"),
  });
  return table;
}

}  // namespace suspension::sph
