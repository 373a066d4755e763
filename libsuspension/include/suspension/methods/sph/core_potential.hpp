// The purely repulsive core potential between SPH fluid particles (§2.2 of the seed paper,
// ref. [28]: "for preventing the formation of artificial structures in the fluid"):
//
//   Phi_core(r) = (f_core a_core / 4) (1 - r^2/a_core^2)^4,   r < a_core;  0 beyond,
//   F(r) = -dPhi/dr = 2 f_core (r/a_core) (1 - r^2/a_core^2)^3   (repulsive),
//   force_over_r(r^2) = (2 f_core / a_core) (1 - r^2/a_core^2)^3   (no square root).
//
// The paper prints the formula with a_cut but names a separate cut-off a_core. We read it
// as a_core (README.md, "choices"): a_core = a (the lattice spacing), so the core does
// nothing at the equilibrium spacing and acts only on pairs closer than a, where the flat
// centre of the Lucy kernel lets the pressure repulsion vanish (the pairing instability).
// Read with a_cut = 2.5 a instead, it would be a long-range repulsion adding about 0.2 K of
// pressure and changing the sound speed. The force constant is f_core = 5 f (f of eq. 6):
// the largest core force, 0.48 f_core at r = 0.38 a_core, must beat the squeeze on the
// first fluid layer at the discs (the attraction of the ring particles (6) and the
// 0.54 K of the compression phase). Measured at c = 0.3 (N = 80^2, two seeds) and c = 0.6
// (N = 100^2) through the equilibration and 3000 steps of flow: with f_core = 2 f pairs
// merged (distance 0.000 a), with 3 f the closest pair came to 0.29 a, with 5 f to 0.34 a
// in the flow and 0.80 a after the equilibration (README, "core potential").
// The force is continuous at a_core with a continuous derivative.
#pragma once

namespace suspension::sph {

class CorePotential {
 public:
  CorePotential() = default;
  // f_core >= 0 (force), a_core > 0 (length).
  CorePotential(double force, double cutoff)
      : f_(force), a_core_(cutoff), a2_(cutoff * cutoff), inv_a2_(1.0 / (cutoff * cutoff)), scale_(2.0 * force / cutoff) {}

  double force() const noexcept { return f_; }
  double cutoff() const noexcept { return a_core_; }
  double cutoff2() const noexcept { return a_core_ * a_core_; }

  // |F|/r (> 0: repulsive) from r^2; 0 for r >= a_core.
  double force_over_r(double r2) const noexcept {
    const double t = 1.0 - r2 * inv_a2_;
    return r2 < a2_ ? scale_ * t * t * t : 0.0;
  }
  // Phi_core(r) from r^2.
  double energy(double r2) const noexcept {
    const double t = 1.0 - r2 * inv_a2_;
    return r2 < a2_ ? 0.25 * f_ * a_core_ * t * t * t * t : 0.0;
  }

 private:
  double f_ = 0, a_core_ = 1, a2_ = 1, inv_a2_ = 1, scale_ = 0;
};

}  // namespace suspension::sph
