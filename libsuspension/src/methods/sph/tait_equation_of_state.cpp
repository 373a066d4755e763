// Tait equation of state, eq. (9) (see tait_equation_of_state.hpp).
#include <suspension/methods/sph/tait_equation_of_state.hpp>

#include <cmath>

namespace suspension::sph {

double TaitEquationOfState::density(double p) const noexcept {
  return rho_ref_ * std::pow(1.0 + p / b_, 1.0 / gamma_);
}

}  // namespace suspension::sph
