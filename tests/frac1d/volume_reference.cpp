// The fluid-volume (Lagrangian) coordinate reference solver (see volume_reference.hpp).
#include "volume_reference.hpp"

#include <suspension/frac1d/nordgren.hpp>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace frac1d_test {
namespace {

constexpr double pi = std::numbers::pi;

void check(int flag, const char* call) {
  if (flag < 0) throw std::runtime_error(std::string("volume reference: ") + call + " failed: " + std::to_string(flag));
}

struct Model {
  double h, E, mu_pad, mu_slurry, q0, t_pad, area;  // area: A = area * w
  int np, ns, n;
  double pad_volume;  // Q_p

  // m of node j and of the centre of cell k at time t
  double node_m(int j, double t) const {
    if (j <= np) return pad_volume * std::pow(static_cast<double>(j) / np, 4.0 / 3.0);
    return pad_volume + (static_cast<double>(j - np) / ns) * (q0 * t - pad_volume);
  }
  double centre_m(int k, double t) const {
    if (k < np) return pad_volume * std::pow((k + 0.5) / np, 4.0 / 3.0);
    return 0.5 * (node_m(k, t) + node_m(k + 1, t));
  }
  // m-size of cell k, not as a difference of node values (round-off in the born zone)
  double cell_m(int k, double t) const {
    if (k < np) return node_m(k + 1, t) - node_m(k, t);
    return (q0 * t - pad_volume) / ns;
  }
  double mu(int k) const { return k < np ? mu_pad : mu_slurry; }

  // w^4 at the cell centres from the cell x-lengths dx (A mean = dm/dx, times the centre/mean
  // ratio of the tip asymptote A ~ m^(1/4): 1 + O((dm/m)^2) away from the tip)
  void centre_w4(double t, const double* dx, std::vector<double>& w4, std::vector<double>& mc) const {
    w4.resize(static_cast<std::size_t>(n));
    mc.resize(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      const double ma = node_m(k, t), c = centre_m(k, t);
      const double dm = cell_m(k, t);
      // (4/3) (mb^(3/4) - ma^(3/4)) / dm without the cancellation of two close powers (the
      // born zone's cells are 1e-5 of their m): ma^(3/4) expm1((3/4) log1p(dm/ma)) / dm
      const double ratio =
          k == 0 ? std::pow(c, 0.25) * (4.0 / 3.0) * std::pow(dm, -0.25)
                 : std::pow(c, 0.25) * (4.0 / 3.0) * std::pow(ma, 0.75) * std::expm1(0.75 * std::log1p(dm / ma)) / dm;
      const double w = ratio * dm / dx[k] / area;
      w4[static_cast<std::size_t>(k)] = w * w * w * w;
      mc[static_cast<std::size_t>(k)] = c;
    }
  }

  void rhs(double t, const double* dx, double* out) const {
    std::vector<double> w4, mc, v(static_cast<std::size_t>(n) + 1);
    centre_w4(t, dx, w4, mc);
    // tip: R = w^4/m is smooth in the graded index; linear extrapolation from the centres
    // at index 1/2 and 3/2 to 0
    const double r0 = w4[0] / mc[0], r1 = w4[1] / mc[1];
    v[0] = pi * E / (512.0 * mu_pad) * (1.5 * r0 - 0.5 * r1);
    const double slurry_age = t - t_pad;
    for (int j = 1; j < n; ++j) {
      const double m = node_m(j, t);
      // m-distances centre to node (half cells in the slurry zone, without cancellation)
      const double dl = j - 1 < np ? m - mc[j - 1] : 0.5 * cell_m(j - 1, t);
      const double dr = j < np ? mc[j] - m : 0.5 * cell_m(j, t);
      const double u = pi * E / 512.0 * (w4[j] - w4[j - 1]) / (mu(j - 1) * dl + mu(j) * dr);
      if (j <= np) {
        v[j] = u;  // material node (pad and interface)
      } else {
        const double m_rate = (m - pad_volume) / slurry_age;  // the node's dm/dt
        const double node_w4 = w4[j - 1] + (w4[j] - w4[j - 1]) * dl / (dl + dr);
        v[j] = u - m_rate / (area * std::pow(node_w4, 0.25));
      }
    }
    v[static_cast<std::size_t>(n)] = 0.0;  // the inlet stays at x = 0
    for (int k = 0; k < n; ++k) out[k] = v[k] - v[k + 1];
  }

  double inlet_width(double t, const double* dx) const {
    std::vector<double> w4, mc;
    centre_w4(t, dx, w4, mc);
    // w0^4 = w_c^4 + (512 mu/(pi E')) (q0/(area w0)) (m_inlet - m_c): Newton in w0
    const double k = 512.0 * mu_slurry / (pi * E) * q0 / area * 0.5 * cell_m(n - 1, t);
    double w = std::pow(w4.back(), 0.25);
    for (int it = 0; it < 50; ++it) {
      const double f = w * w * w * w - k / w - w4.back();
      const double df = 4.0 * w * w * w + k / (w * w);
      const double step = f / df;
      w -= step;
      if (std::abs(step) < 1e-15 * w) break;
    }
    return w;
  }
};

int rhs_callback(double t, N_Vector y, N_Vector ydot, void* data) {
  static_cast<const Model*>(data)->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

}  // namespace

VolumeReferenceResult volume_reference(const VolumeReferenceCase& c, int pad_cells,
                                       int slurry_cells, double rtol, double birth_fraction) {
  if (pad_cells < 2 || slurry_cells < 1) throw std::invalid_argument("volume reference: too few cells");
  const auto wall = std::chrono::steady_clock::now();
  Model m;
  m.h = c.height;
  m.E = c.modulus;
  m.mu_pad = c.viscosity * c.closure->relative_viscosity(0.0);
  m.mu_slurry = c.viscosity * c.closure->relative_viscosity(c.concentration);
  m.q0 = c.rate;
  m.t_pad = c.pad_end;
  m.area = pi * c.height / 4.0;
  m.np = pad_cells;
  m.ns = slurry_cells;
  m.n = pad_cells + slurry_cells;
  m.pad_volume = c.rate * c.pad_end;

  // The pad at t_p: Nordgren's similarity solution, w = a f(x/l), m(x) = area a l I(x/l).
  const suspension::frac1d::NordgrenSimilarity sim(20000);
  const auto scale = sim.scales(c.modulus, c.rate, m.mu_pad, c.height, c.pad_end);
  const double total = sim.tail_integral(0.0);
  std::vector<double> x(static_cast<std::size_t>(m.n) + 1);
  // The born slurry zone: eps = q0 dt at the steady inner profile, x from the inlet.
  const double dt = birth_fraction * c.pad_end, t_birth = c.pad_end + dt;
  const double k = 512.0 * m.mu_slurry * c.rate / (pi * c.modulus * m.area);
  const double w_e = scale.width_scale * sim.profile(0.0);
  const double eps = c.rate * dt;
  const auto born_w4 = [&](double mm) {
    return std::pow(std::pow(w_e, 5) + 1.25 * k * (mm - m.pad_volume), 0.8);
  };
  const double w_in4 = born_w4(m.pad_volume + eps);
  const double shift = (w_in4 - std::pow(w_e, 4)) / (k * m.area);
  for (int j = m.np; j <= m.n; ++j) {
    const double mm = m.pad_volume + (static_cast<double>(j - m.np) / m.ns) * eps;
    x[static_cast<std::size_t>(j)] = (w_in4 - born_w4(mm)) / (k * m.area);
  }
  for (int j = 0; j < m.np; ++j) {
    // xi with I(xi) = total * m_j/Q_p (I decreasing from total at 0 to 0 at 1): bisection
    const double target = total * m.node_m(j, t_birth) / m.pad_volume;
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 200 && hi - lo > 1e-16; ++it) {
      const double mid = 0.5 * (lo + hi);
      (sim.tail_integral(mid) > target ? lo : hi) = mid;
    }
    x[static_cast<std::size_t>(j)] = 0.5 * (lo + hi) * scale.length + shift;
  }

  SUNContext ctx = nullptr;
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  N_Vector y = N_VNew_Serial(m.n, ctx), atol = N_VNew_Serial(m.n, ctx);
  double* yd = N_VGetArrayPointer(y);
  double* ad = N_VGetArrayPointer(atol);
  for (int i = 0; i < m.n; ++i) {
    yd[i] = x[static_cast<std::size_t>(i)] - x[static_cast<std::size_t>(i) + 1];
    ad[i] = 1e-3 * rtol * yd[i];
  }
  void* mem = CVodeCreate(CV_BDF, ctx);
  SUNMatrix band = SUNBandMatrix(m.n, 1, 1, ctx);
  SUNLinearSolver ls = SUNLinSol_Band(y, band, ctx);
  VolumeReferenceResult out;
  try {
    check(CVodeInit(mem, rhs_callback, t_birth, y), "CVodeInit");
    check(CVodeSVtolerances(mem, rtol, atol), "CVodeSVtolerances");
    check(CVodeSetUserData(mem, &m), "CVodeSetUserData");
    check(CVodeSetMaxNumSteps(mem, 1000000), "CVodeSetMaxNumSteps");
    check(CVodeSetLinearSolver(mem, ls, band), "CVodeSetLinearSolver");
    check(CVodeSetStopTime(mem, c.end), "CVodeSetStopTime");
    double t = t_birth;
    check(CVode(mem, c.end, y, &t, CV_NORMAL), "CVode");
    long steps = 0;
    CVodeGetNumSteps(mem, &steps);
    out.steps = steps;
    double l = 0.0, front = 0.0;
    for (int i = 0; i < m.n; ++i) {
      l += yd[i];
      if (i >= m.np) front += yd[i];
    }
    out.length = l;
    out.front = front;
    out.inlet_width = m.inlet_width(c.end, yd);
    out.inlet_pressure = c.modulus * out.inlet_width / (2.0 * c.height);
  } catch (...) {
    SUNLinSolFree(ls);
    SUNMatDestroy(band);
    CVodeFree(&mem);
    N_VDestroy(y);
    N_VDestroy(atol);
    SUNContext_Free(&ctx);
    throw;
  }
  SUNLinSolFree(ls);
  SUNMatDestroy(band);
  CVodeFree(&mem);
  N_VDestroy(y);
  N_VDestroy(atol);
  SUNContext_Free(&ctx);
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
  return out;
}

}  // namespace frac1d_test
