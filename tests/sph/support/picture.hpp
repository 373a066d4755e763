// The particles of an SPH channel like Fig. 2 (right) of the seed paper, through
// suspension::plot (gnuplot): fluid particles as dots coloured by their summation density
// rho_i / rho0 on [0.95, 1.05] (the check that the equilibration left no voids: a void shows as a gap and
// a blue rim), wall particles grey, disc ring particles black.
#pragma once

#include <suspension/methods/sph/sph_simulation.hpp>

#include <filesystem>
#include <string>

namespace suspension::sph {

// Throws suspension::Error if gnuplot is missing or fails.
void plot_density_field(const SphSimulation& simulation, const std::filesystem::path& png, const std::string& title);

}  // namespace suspension::sph
