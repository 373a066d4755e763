// PNGs of a run through suspension::plot (gnuplot): the particles like Fig. 2 (left) of
// the paper, the steady profile with its fitted parabola, and the series v_av(t), T(t)
// with the detected start of the steady state.
#pragma once

#include <suspension/run/estimates.hpp>
#include <suspension/engine/simulation.hpp>
#include <suspension/io/plot.hpp>

#include <filesystem>
#include <string>

#include "estimator.hpp"
#include "series.hpp"

namespace suspension::channel {

// Fluid particles as dots, wall rows in grey, disc member particles in red, each disc as
// a circle of its radius with a line from the centre along its orientation.
void plot_particles(const Snapshot& snapshot, const std::string& title, const std::filesystem::path& png);
// Top: vx(y) with error bars, the fitted parabola, bins left out of the fit marked;
// bottom: the temperature profile.
void plot_profile(const ProfileEstimate& profile, const Estimates& estimates, const std::filesystem::path& png);
// v_av(t) and T(t), the steady window and its mean.
void plot_series(const Series& series, const Estimates& estimates, const std::filesystem::path& png);

}  // namespace suspension::channel
