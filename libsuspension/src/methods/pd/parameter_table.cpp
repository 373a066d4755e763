// The PD scene keys, described once (parameter_table.hpp). To add a key: a member with its
// default in pd::Parameters, one entry here, and the README table regenerated
// (SUSPENSION_UPDATE_README=1 build/bin/parameter_table_tests; src/methods/pd/README.md).
#include <suspension/engine/channel_parameters.hpp>
#include <suspension/methods/pd/parameter_table.hpp>

namespace suspension::pd {

const std::vector<engine::Parameter<Parameters>>& parameter_table() {
  using engine::choice;
  using engine::flag;
  using engine::number;
  using P = Parameters;
  static const auto table = engine::channel_parameters_and<P>({
      number<P, &P::time_step_ratio>("time_step", "time_step_ratio", "t*", {0.0, 0.2, true, false},
                                     "dt / t* (§3: 0.01; stable to 0.02 at c = 0.6, README)"),
      number<P, &P::cutoff_ratio>("cutoff", "cutoff_ratio", "1 (a_cut / a)", {1.2, 4.0, false, false},
                                  "a_cut / a of the pair law (6) (§3: 2.1)"),
      number<P, &P::initial_viscosity>("initial_viscosity", "initial_viscosity_input",
                                       "mass/time (<= 0: built-in estimate)", yaml::non_negative(),
                                       "mu0 of the initial Poiseuille profile in paper units at N; 0: the "
                                       "built-in estimate 0.34 sqrt(N0/N)"),
      number<P, &P::fluid_exclusion>("fluid_exclusion", "fluid_exclusion",
                                     "a0 (disc displaces the fluid of pi (R_r + this a0)^2)", {0.0, 2.0, false, false},
                                     "a disc displaces the fluid sites of its effective area pi (R_r + this a0)^2"),
      choice<P, &P::disc_wall>("disc_wall", "disc_wall", {"paper", "repulsive"},
                               "the law between disc members and wall particles: the full eq. (6), as the "
                               "paper's disc-fluid pairs (the wall rows are frozen fluid), or its repulsive "
                               "branch only, the disc-disc law (no adhesion of discs to the walls; README)"),
      choice<P, &P::pair_kernel>("pair_kernel", "pair_kernel", {"rows4", "cluster"},
                                 "the pair-force kernel: rows4, the Verlet list's rows four pairs per "
                                 "evaluation; cluster, 4 x 4 tiles of clusters of 4 particles for every pair "
                                 "with a fluid end (the same law, another summation order; README)"),
      flag<P, &P::thermostat_on>("thermostat.enabled", "thermostat",
                                 "the Berendsen strip thermostat; false: NVE-like runs"),
      number<P, &P::strip_width>("thermostat.strip_width", "thermostat_strip_width", "a", {0.0, 1e6, true, false},
                                 "the thermostat acts on the strip x in [0, w); also the width of the "
                                 "temperature bins")
          .with_allowed_text("(0, L/a)"),
      number<P, &P::time_constant>("thermostat.time_constant", "thermostat_time_constant", "t*", yaml::positive(),
                                   "Berendsen tau"),
      number<P, &P::temperature>("thermostat.temperature", "thermostat_temperature",
                                 "f a (thermal kinetic energy per particle)", yaml::positive(),
                                 "T0 / (f a), T = thermal kinetic energy per particle"),
  });
  return table;
}

}  // namespace suspension::pd
