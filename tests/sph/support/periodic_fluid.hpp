// A pure SPH fluid in a doubly periodic box: the model of §2.2 (Lucy kernel, Tait EOS,
// Monaghan viscosity, core potential, eq. 9) without walls and discs, integrated by the
// same kick-drift-kick step as the channel (SphSimulation). It is the laboratory of the
// verification tests: the shear wave v_x = U sin(2 pi y / L) that must decay as
// exp(-nu k^2 t) with the model's nu, the uniform lattice density, momentum conservation,
// the absence of pairing (tensile) clumps, and the largest stable time step.
//
// Units: any consistent set; the defaults are the paper's reference system (m = 0.09,
// a = 0.3, f = 0.3, v_s = sqrt(6 f a / m), rho0 = m / a0^2 = 1).
#pragma once

#include <suspension/particles/pair_forces.hpp>
#include <suspension/particles/random.hpp>
#include <suspension/particles/verlet_list.hpp>
#include <suspension/methods/sph/accumulator.hpp>
#include <suspension/methods/sph/pair_loops.hpp>
#include "periodic_box.hpp"
#include <suspension/methods/sph/tait_equation_of_state.hpp>

#include <cstdint>
#include <vector>

namespace suspension::sph {

class PeriodicFluid {
 public:
  struct Params {
    int columns = 40, rows = 40;      // square lattice of columns x rows particles
    double spacing = 0.3;             // a0 (box = columns a0 x rows a0)
    double distance = 0.3;            // a (eps a^2, default core cut-off)
    double mass = 0.09;               // m
    double force = 0.3;               // f (core force constant)
    double cutoff_ratio = 2.5;        // a_cut / a
    double alpha = 0.5, beta = 0.23, epsilon = 0.001;  // as the channel (README)
    int gamma = 7;
    double stiffness = 1.0 / 7.0;     // B / (rho0 v_s^2)
    double sound_speed = 0;           // v_s; <= 0: sqrt(6 f a / m)
    double background_pressure = 0.01;  // p of the unperturbed lattice / K
    double core_force = 5.0;          // f_core / f (as the channel, README)
    double core_cutoff = 1.0;         // a_core / a
    double time_step = 0.02;          // dt / t*, t* = 2 pi sqrt(m a / 6 f)
    bool extrapolate_velocity = false;  // velocity in S_ij (as Parameters::extrapolate_velocity)
    double skin = 0.3;                // Verlet skin / a
    int threads = 1;
  };

  explicit PeriodicFluid(const Params& params);

  const Params& params() const { return p_; }
  const PeriodicBox& box() const { return box_; }
  double time_step() const { return dt_; }
  void set_time_step(double dt) { dt_ = dt; }
  double time() const { return time_; }
  double kinematic_viscosity() const { return law_.viscosity.kinematic_viscosity(); }
  double sound_speed() const { return sound_speed_; }
  double time_unit() const { return time_unit_; }
  double nominal_density() const { return rho0_; }   // m / a0^2
  double lattice_density() const { return rho_lattice_; }  // summation density of the perfect lattice
  const TaitEquationOfState& equation_of_state() const { return eos_; }
  const SphPairLaw& law() const { return law_; }
  std::size_t size() const { return x.size(); }

  // State (public for tests: edit, then call refresh()).
  std::vector<double> x, y, vx, vy;
  std::vector<double> fx, fy;          // pair forces at the current state
  std::vector<double> density, pressure;

  // Recompute the list, densities, pressures and forces from x, y, vx, vy.
  void refresh();
  // One kick-drift-kick step (see SphSimulation): dt fixed, body force gx along x.
  void step(double gx = 0.0);
  void advance(std::int64_t steps, double gx = 0.0);

  double momentum_x() const;
  double momentum_y() const;
  double kinetic_energy() const;
  // Internal energy of the barotropic fluid, sum_i m u(rho_i), u = int p/rho^2 drho from
  // rho_ref, plus the core potential energy: with kinetic_energy() the total that the
  // inviscid equations conserve (and the viscous term only lowers).
  double potential_energy() const;
  // Sum of the pair forces (should vanish to rounding).
  double force_sum_x() const;
  double force_sum_y() const;
  // Smallest pair distance (over the listed pairs).
  double minimum_pair_distance() const;
  // Throws suspension::Error naming the step if a particle has a non-finite state, moves
  // faster than 5 v_s, or a density leaves (0.5, 1.5) rho_ref.
  void check_health() const;
  std::int64_t steps() const { return steps_; }

 private:
  void rebuild();
  void compute_forces(const std::vector<double>& ux, const std::vector<double>& uy);

  Params p_;
  PeriodicBox box_;
  SphPairLaw law_;
  TaitEquationOfState eos_;
  double dt_ = 0, time_ = 0, sound_speed_ = 0, time_unit_ = 0, rho0_ = 0, rho_lattice_ = 0, skin_ = 0;
  std::int64_t steps_ = 0;
  particles::PairList pairs_;
  std::vector<double> x_build_, y_build_;
  std::vector<double> pressure_term_, ux_, uy_;
  ScalarAccumulator density_acc_;
  particles::ForceAccumulator force_acc_;
  const particles::Kind* no_kinds_ = nullptr;
};

}  // namespace suspension::sph
