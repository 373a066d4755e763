// The viscous term of the SPH momentum equation, eq. (9) of the seed paper (Monaghan,
// ref. [27]; Cleary's form):
//
//   S_ij = - 16 mu_i mu_j / (rho_i rho_j (mu_i + mu_j)) * (v_ij . r_ij) / (r_ij^2 + eps a^2),
//   mu_i = alpha a_cut v_s rho_i / 8,    alpha = 0.5, eps = 0.001 (§3),
//   v_ij = v_j - v_i, r_ij = r_j - r_i  (so v_ij . r_ij = (v_i - v_j) . (r_i - r_j)),
// with the paper's second coefficient beta/(a_cut v_s) = 0.23, which §2.2 does not place,
// read as a kinematic viscosity added in the same form (README, "choices: beta"):
//   mu_i = nu rho_i,   nu = (alpha / 8 + beta) a_cut v_s   (beta in units of a_cut v_s).
// beta = 0 is the literal (9). Since mu_i is proportional to rho_i the prefactor
// simplifies exactly to 16 nu / (rho_i + rho_j) (one division per pair).
//
// Continuum limit (README.md, derivation): with e_ij = (r_i - r_j)/|r_i - r_j| in the
// momentum equation, the term gives dv/dt = nu (lap v + 2 grad div v): a Newtonian fluid
// of kinematic shear viscosity nu (= alpha a_cut v_s / 8 for beta = 0) in 2D (mu = rho nu), with
// the kernel normalised as in lucy_kernel.hpp. The factor 16 (= 2 (d+2) x 2 for the
// harmonic mean) is what makes the 2D shear viscosity exactly mu; tests/sph checks it
// by the decay of a shear wave and by Poiseuille flow.
#pragma once

namespace suspension::sph {

class MonaghanViscosity {
 public:
  MonaghanViscosity() = default;
  // alpha > 0, beta >= 0 (units of a_cut v_s), support a_cut > 0, sound speed v_s > 0,
  // eps >= 0, a > 0 (the particle size of the eps a^2 regulariser).
  MonaghanViscosity(double alpha, double beta, double support, double sound_speed, double epsilon, double distance)
      : nu_((alpha / 8.0 + beta) * support * sound_speed), eps_a2_(epsilon * distance * distance) {}

  // nu = (alpha / 8 + beta) a_cut v_s (length^2/time), the kinematic viscosity of the model.
  double kinematic_viscosity() const noexcept { return nu_; }
  // mu_i = nu rho_i (mass/time in 2D).
  double dynamic_viscosity(double rho) const noexcept { return nu_ * rho; }
  double regulariser() const noexcept { return eps_a2_; }  // eps a^2

  // S_ij from the densities, v_ij . r_ij = (v_i - v_j).(r_i - r_j), and r^2. S_ij > 0 for
  // approaching particles (it then adds to the pressure repulsion), < 0 for receding ones.
  double term(double rho_i, double rho_j, double v_dot_r, double r2) const noexcept {
    return -16.0 * nu_ * v_dot_r / ((rho_i + rho_j) * (r2 + eps_a2_));
  }
  // The same, literally as written in (9) (for tests: equal to term() to rounding).
  double term_as_written(double rho_i, double rho_j, double v_dot_r, double r2) const noexcept {
    const double mu_i = dynamic_viscosity(rho_i), mu_j = dynamic_viscosity(rho_j);
    return -16.0 * mu_i * mu_j / (rho_i * rho_j * (mu_i + mu_j)) * v_dot_r / (r2 + eps_a2_);
  }

 private:
  double nu_ = 0, eps_a2_ = 0;
};

}  // namespace suspension::sph
