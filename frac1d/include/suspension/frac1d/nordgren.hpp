// Nordgren's (1972) zero-leak-off similarity solution of the PKN fracture, computed here
// from its ODE (not quoted), for the initial state of frac1d and for its verification.
//
// PKN with no leak-off (one wing injected at rate q0 at x = 0):
//   w_t = D (w^4)_xx,  D = E'/(128 mu h),  -(pi E'/(512 mu)) (w^4)_x = q0 at x = 0,  w(l) = 0.
// With w = a t^(1/5) f(xi), xi = x/l, l = b t^(4/5) and D a^3 = b^2 the profile solves
//   (f^4)'' = f/5 - (4/5) xi f',   f(1) = 0,   tip f ~ (0.6 (1 - xi))^(1/3),
// and volume balance gives (pi h/4) a b J = q0 with J = int_0^1 f. Hence
//   l(t)   = L (E' q0^3 / (2 mu h^4))^(1/5) t^(4/5),     L = (pi J)^(-3/5)         ~ 0.6646
//   w(0,t) = W (2 mu q0^2 / (E' h))^(1/5) t^(1/5),       W = f(0) (1024/(pi J)^2)^(1/5) ~ 2.5435
// (REFERENCES.md section 2). The ODE is integrated from the tip, where it is singular, in
// the regular variable sigma = (1 - xi)^(1/3) (f is then ~ linear in sigma), by classical
// RK4; see frac1d/README.md.
#pragma once

#include <vector>

namespace suspension::frac1d {

class NordgrenSimilarity {
 public:
  // Integrate the similarity ODE with `steps` RK4 steps in sigma (error ~ steps^-4).
  explicit NordgrenSimilarity(int steps = 4000);

  double tip_value() const { return f0_; }             // f(0)
  double integral() const { return integral_; }        // J = int_0^1 f dxi
  double length_constant() const;                      // L ~ 0.6646
  double width_constant() const;                       // W ~ 2.5435
  // Residual of the first integral (f^4)' + (4/5) xi f + int_xi^1 f = 0 (should be ~0),
  // evaluated by finite differences on the table: a check that can fail.
  double max_first_integral_residual() const;

  // Profile f(xi) and I(xi) = int_xi^1 f, by cubic Hermite interpolation in sigma.
  double profile(double xi) const;
  double tail_integral(double xi) const;

  // Dimensional solution (SI): one wing of rate q0 [m^3/s], modulus E' [Pa], viscosity mu
  // [Pa s], height h [m], time t [s].
  struct Scales {
    double length;       // l(t) [m]
    double width_scale;  // a t^(1/5) [m]: w(x,t) = width_scale * f(x/l)
  };
  Scales scales(double modulus, double rate, double viscosity, double height, double t) const;
  double length(double modulus, double rate, double viscosity, double height, double t) const;
  double inlet_width(double modulus, double rate, double viscosity, double height,
                     double t) const;

 private:
  void hermite(double sigma, double& f, double& tail) const;
  std::vector<double> sigma_, f_, df_, tail_, dtail_;
  double f0_ = 0, integral_ = 0;
};

}  // namespace suspension::frac1d
