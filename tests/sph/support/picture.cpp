// Fig. 2 (right)-like picture of an SPH channel (see picture.hpp).
#include <suspension/io/plot.hpp>
#include "picture.hpp"

#include <sstream>

namespace suspension::sph {

void plot_density_field(const SphSimulation& simulation, const std::filesystem::path& png, const std::string& title) {
  const auto snapshot = simulation.snapshot();
  const auto& rho = simulation.density();
  const double rho0 = simulation.derived().fluid_density;
  plot::Series fluid, walls, members;
  fluid.title = "fluid (colour: rho_i / rho_0)";
  fluid.style = "points";
  fluid.extra = "pt 7 ps 0.5 lc palette";
  walls.title = "walls";
  walls.style = "points";
  walls.extra = "pt 7 ps 0.35 lc rgb '#909090'";
  members.title = "proppant ring particles";
  members.style = "points";
  members.extra = "pt 7 ps 0.35 lc rgb '#000000'";
  for (std::size_t i = 0; i < snapshot.x.size(); ++i) {
    switch (snapshot.kind[i]) {
      case 0:
        fluid.x.push_back(snapshot.x[i]);
        fluid.y.push_back(snapshot.y[i]);
        fluid.y_error.push_back(rho[i] / rho0);  // third column: the colour
        break;
      case 1:
        walls.x.push_back(snapshot.x[i]);
        walls.y.push_back(snapshot.y[i]);
        break;
      default:
        members.x.push_back(snapshot.x[i]);
        members.y.push_back(snapshot.y[i]);
    }
  }
  plot::Figure figure;
  figure.title = title;
  figure.x_label = "x (flow direction)";
  figure.y_label = "y";
  figure.width = figure.height = 900;
  std::ostringstream ranges;
  const double l = snapshot.length, margin = 0.03 * l;
  ranges << "set size ratio -1\nset cbrange [0.95:1.05]\nset palette defined (0 '#2040c0', 1 '#f0f0f0', 2 '#c02020')\n"
         << "set key outside top center horizontal\nset xrange [" << -margin << ":" << l + margin << "]\nset yrange ["
         << -margin << ":" << l + margin << "]\nset cblabel 'rho_i / rho_0'";
  figure.extra_commands = ranges.str();
  figure.series = {fluid, walls};
  if (!members.x.empty()) figure.series.push_back(members);
  plot::to_png(figure, png);
}

}  // namespace suspension::sph
