// The equation of state of the SPH fluid, eq. (9) of the seed paper (Monaghan's Tait
// form, ref. [27]):
//
//   p(rho) = B ((rho / rho_ref)^gamma - 1),    gamma = 7,   B = rho0 v_s^2 / 7  (§3),
//
// so that the bulk modulus at the reference density is K = rho dp/drho = gamma B =
// rho0 v_s^2 and the sound speed is v_s: "K" of the equilibration procedure (§2.2, "until
// the pressure reaches 0.01 K") is this K. B and K stay fixed; the reference density
// rho_ref is what the equilibration moves (0.8 rho0, then raised until the mean pressure
// is 0.01 K; see README.md).
#pragma once

namespace suspension::sph {

class TaitEquationOfState {
 public:
  TaitEquationOfState() = default;
  // B > 0 (pressure units), rho_ref > 0, gamma >= 1 (integer exponent).
  TaitEquationOfState(double coefficient, double reference_density, int gamma)
      : b_(coefficient), rho_ref_(reference_density), inv_rho_ref_(1.0 / reference_density), gamma_(gamma) {}

  double coefficient() const noexcept { return b_; }          // B
  double reference_density() const noexcept { return rho_ref_; }  // rho_ref
  int gamma() const noexcept { return gamma_; }
  double bulk_modulus() const noexcept { return gamma_ * b_; }  // K = gamma B at rho_ref
  void set_reference_density(double rho_ref) noexcept {
    rho_ref_ = rho_ref;
    inv_rho_ref_ = 1.0 / rho_ref;
  }

  // p(rho).
  double pressure(double rho) const noexcept { return b_ * (power(rho * inv_rho_ref_) - 1.0); }
  // The inverse: rho(p) = rho_ref (1 + p/B)^(1/gamma) (p > -B).
  double density(double p) const noexcept;

 private:
  double power(double x) const noexcept {  // x^gamma by repeated squaring (gamma = 7: 4 multiplies)
    double result = 1.0, base = x;
    for (int e = gamma_; e > 0; e >>= 1) {
      if (e & 1) result *= base;
      base *= base;
    }
    return result;
  }
  double b_ = 1, rho_ref_ = 1, inv_rho_ref_ = 1;
  int gamma_ = 7;
};

}  // namespace suspension::sph
