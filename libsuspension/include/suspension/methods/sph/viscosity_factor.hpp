// The shear viscosity that the SPH viscous term (9) actually gives, relative to the
// continuum value nu = alpha a_cut v_s / 8 (README.md, "the model viscosity").
//
// For a shear wave v_x = U sin(k y), the viscous acceleration of (9) is -lambda v_x with
//   lambda / (nu k^2) = (8 / k^2) sum_j V_j (1 - cos(k y_j)) x_j^2 G(r_j) / r_j^2 * reg(r_j),
// G = -(1/r) w'(r), reg = r^2 / (r^2 + eps a^2), V_j = m / rho_j (the sum over the
// neighbours j of a particle, at offsets (x_j, y_j)). Two evaluations of the sum:
//  * continuum_shear_factor: neighbours as a continuum (the SPH integral approximation);
//    = int_0^h r G reg (pi - 2 pi J1(kr)/(kr)) dr * 8/k^2, which tends to 1 as kh -> 0
//    (the derivation of nu: 1 + O((kh)^2), 0.998 at kh = 0.39);
//  * layered_shear_factor: neighbours on rows y = n a0 that slide past each other (a
//    square lattice in shear flow: the registry along x is averaged), line density 1/a0,
//    V_j = a0^2. At a_cut = 2.5 a0 this is 0.916 (and 0.963 at 3 a0, 0.987 at 4 a0): the
//    viscosity of the paper's SPH fluid in layered flow, which is how the lattice of §2
//    shears in a channel at c = 0. tests/sph checks both against measured decay rates.
#pragma once

#include <suspension/methods/sph/lucy_kernel.hpp>

namespace suspension::sph {

// k = 0 gives the long-wave limit. eps_a2 = eps a^2 (length^2).
double continuum_shear_factor(const SmoothingKernel& kernel, double k, double eps_a2);
double layered_shear_factor(const SmoothingKernel& kernel, double spacing, double k, double eps_a2);

}  // namespace suspension::sph
