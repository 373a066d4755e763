// The purely repulsive core potential between SPH fluid particles (§2.2 of the seed paper,
// ref. [28]: "for preventing the formation of artificial structures in the fluid"):
//
//   Phi_core(r) = (f_core a_core / 4) (1 - r^2/a_core^2)^4,   r < a_core;  0 beyond,
//   F(r) = -dPhi/dr = 2 f_core (r/a_core) (1 - r^2/a_core^2)^3   (repulsive),
//   force_over_r(r^2) = (2 f_core / a_core) (1 - r^2/a_core^2)^3   (no square root).
//
// The paper prints the formula with a_cut but names a separate cut-off a_core. We read it
// as a_core (README.md, "choices"): a_core = a (the lattice spacing) and f_core = f (the
// force constant of (6)), so the core does nothing at the equilibrium spacing and acts
// only on pairs closer than a, where the flat centre of the Lucy kernel lets the pressure
// repulsion vanish (the pairing instability). Read with a_cut = 2.5 a instead, it would be
// a long-range repulsion adding about 0.2 K of pressure and changing the sound speed.
// The force is continuous at a_core with a continuous derivative.
#pragma once

namespace suspension::sph {

class CorePotential {
 public:
  CorePotential() = default;
  // f_core >= 0 (force), a_core > 0 (length).
  CorePotential(double force, double cutoff)
      : f_(force), a_core_(cutoff), inv_a2_(1.0 / (cutoff * cutoff)), scale_(2.0 * force / cutoff) {}

  double force() const noexcept { return f_; }
  double cutoff() const noexcept { return a_core_; }
  double cutoff2() const noexcept { return a_core_ * a_core_; }

  // |F|/r (> 0: repulsive) from r^2; 0 for r >= a_core.
  double force_over_r(double r2) const noexcept {
    const double t = 1.0 - r2 * inv_a2_;
    return t > 0.0 ? scale_ * t * t * t : 0.0;
  }
  // Phi_core(r) from r^2.
  double energy(double r2) const noexcept {
    const double t = 1.0 - r2 * inv_a2_;
    return t > 0.0 ? 0.25 * f_ * a_core_ * t * t * t * t : 0.0;
  }

 private:
  double f_ = 0, a_core_ = 1, inv_a2_ = 1, scale_ = 0;
};

}  // namespace suspension::sph
