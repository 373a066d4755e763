// frac1d_volume_reference: the convergence study of the fluid-volume coordinate reference
// (volume_reference.hpp) on frac1d's pad-slurry case, Richardson-extrapolated, with its
// uncertainty; writes the report to the file given (frac1d/results/pad_slurry_volume_reference.txt).
//   frac1d_volume_reference frac1d/results/pad_slurry_volume_reference.txt
#include <suspension/io/atomic_file.hpp>
#include <suspension/frac1d/convergence.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <vector>

#include "volume_reference.hpp"

using namespace frac1d_test;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: frac1d_volume_reference OUT.txt\n";
    return 2;
  }
  suspension::frac1d::FrontCase pad_slurry;
  for (const auto& c : suspension::frac1d::front_cases())
    if (c.name == "pad-slurry") pad_slurry = c;
  const VolumeReferenceCase c = volume_reference_case(pad_slurry.params);
  const double rtol = 1e-11;
  std::vector<int> cells = {100, 200, 400, 800, 1600, 3200};
  std::vector<VolumeReferenceResult> r;
  std::ostringstream out;
  char line[512];
  out << "# Independent reference for frac1d's pad-slurry case (issue 17): the fluid-volume\n"
         "# (Lagrangian) coordinate solver tests/frac1d/volume_reference.cpp, its own convergence\n"
         "# study and Richardson extrapolation. Made by: frac1d_volume_reference " << argv[1] << "\n"
         "# Case: " << pad_slurry.description << "; h = 20 m, E' = 2.5e10 Pa, mu0 = 0.1 Pa s,\n"
         "# q0 = 0.02 m^3/s, Maron-Pierce c* = 0.77 (A = 2, regularised at c_max = 0.6), T = 500 s.\n"
         "# cells = N (pad N/4, slurry 3N/4), rtol " << rtol << ", birth step 1e-3 t_p.\n"
         "# units: l, front [m], w0 [m], p0 [Pa]\n";
  std::snprintf(line, sizeof line, "%6s %18s %20s %18s %18s %8s %8s\n", "cells", "l", "w0", "p0",
                "front", "steps", "wall_s");
  out << line;
  for (int n : cells) {
    r.push_back(volume_reference(c, n / 4, n - n / 4, rtol));
    const auto& v = r.back();
    std::snprintf(line, sizeof line, "%6d %18.10f %20.14e %18.8f %18.10f %8ld %8.2f\n", n, v.length,
                  v.inlet_width, v.inlet_pressure, v.front, v.steps, v.wall_seconds);
    out << line;
    std::cout << line << std::flush;
  }
  const auto get = [](const VolumeReferenceResult& v, int q) {
    return q == 0 ? v.length : q == 1 ? v.inlet_width : q == 2 ? v.inlet_pressure : v.front;
  };
  const char* names[] = {"l", "w0", "p0", "front"};
  out << "# observed orders log2(|f_N - f_2N| / |f_2N - f_4N|), N = 100, 200, ...\n";
  for (int q = 0; q < 4; ++q) {
    out << "order " << names[q];
    for (std::size_t k = 0; k + 2 < r.size(); ++k) {
      std::snprintf(line, sizeof line, " %.3f",
                    std::log2(std::abs(get(r[k], q) - get(r[k + 1], q)) /
                              std::abs(get(r[k + 1], q) - get(r[k + 2], q))));
      out << line;
    }
    out << "\n";
  }
  // Richardson with order 2 from the last two, and from the two before: their difference
  // is the stated uncertainty; also the sensitivity to rtol and to the birth step at 800 cells.
  const auto richardson = [&](std::size_t k, int q) {
    return get(r[k + 1], q) + (get(r[k + 1], q) - get(r[k], q)) / 3.0;
  };
  const VolumeReferenceResult tight = volume_reference(c, 200, 600, 1e-12);
  const VolumeReferenceResult birth = volume_reference(c, 200, 600, rtol, 1e-4);
  out << "# reference = Richardson (order 2) of 1600 and 3200 cells; uncertainty = |that - the\n"
         "# same from 800 and 1600| relative; rtol and birth = relative change at 800 cells from\n"
         "# rtol 1e-11 to 1e-12 and from birth step 1e-3 t_p to 1e-4 t_p\n";
  const std::size_t last = r.size() - 2;
  for (int q = 0; q < 4; ++q) {
    const double ref = richardson(last, q), before = richardson(last - 1, q);
    std::snprintf(line, sizeof line,
                  "reference %-5s = %.12g  uncertainty %.1e  rtol %.1e  birth %.1e\n", names[q], ref,
                  std::abs(ref / before - 1.0), std::abs(get(tight, q) / get(r[3], q) - 1.0),
                  std::abs(get(birth, q) / get(r[3], q) - 1.0));
    out << line;
  }
  suspension::write_text_atomically(argv[1], out.str());
  std::cout << out.str();
  return 0;
}
