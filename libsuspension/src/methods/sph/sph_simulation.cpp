// The SPH channel simulation (see sph_simulation.hpp): construction (§2), the SPH force
// model of the engine's step, measurements and health checks (the equilibration of §2.2:
// equilibration.cpp; checkpoints and parameters: sph_checkpoint.cpp).
#include <suspension/core/error.hpp>
#include <suspension/particles/channel_lattice.hpp>
#include <suspension/engine/health.hpp>
#include <suspension/engine/leapfrog.hpp>
#include <suspension/engine/measurements.hpp>
#include <suspension/rigid/placement.hpp>
#include <suspension/methods/sph/fluid_filling.hpp>
#include <suspension/methods/sph/sph_simulation.hpp>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>

namespace suspension::sph {

using particles::Kind;

namespace {
int thread_count(const Parameters& p) { return p.threads < 1 ? 1 : p.threads; }
}  // namespace

SphSimulation::SphSimulation(const Parameters& params)
    : ChannelMethod(params.seed),
      params_(params),
      derived_(derive(params)),
      disc_law_(interactions::SplinePair::make(derived_.distance, derived_.force,
                                     params.disc_fluid_cutoff > 1.0 ? params.disc_fluid_cutoff : params.cutoff_ratio)),
      disc_law_repulsive_(params.disc_fluid_cutoff == 1.0),
      contact_law_(interactions::RepulsivePair::make(derived_.distance, derived_.force)),
      no_slip_(params.solid_boundary == SolidBoundary::no_slip) {
  system_.scale = derived_;
  system_.threads = thread_count(params_);
  const Derived& d = derived_;
  law_.kernel = SmoothingKernel(d.cutoff);
  law_.viscosity =
      MonaghanViscosity(params_.alpha, params_.beta, d.cutoff, d.sound_speed, params_.epsilon, d.distance);
  law_.core = CorePotential(d.core_force, d.core_cutoff);
  law_.mass = d.mass;
  eos_ = TaitEquationOfState(d.eos_coefficient, d.fluid_density, params_.gamma);
  build_initial_state();
}

std::string SphSimulation::step_text() const {
  return report_.done ? "step " + std::to_string(system_.step) : "equilibration step " + std::to_string(report_.steps);
}

void SphSimulation::build_initial_state() {
  const Derived& d = derived_;
  const double a = d.distance;
  const auto lattice = particles::make_channel_lattice(d.columns, d.spacing, params_.wall_rows);
  system_.box = lattice.box;
  walls_.length = d.length;
  walls_.mirror = params_.wall_velocity == WallVelocity::mirror;
  walls_.mirror_limit = params_.mirror_limit;
  walls_.min_distance = 0.05 * d.spacing;

  // Discs first: the fluid lattice sites they cover are removed (the voids this leaves
  // are what the equilibration closes).
  const auto centres = engine::place_disc_centres(
      system_, {params_.placement, params_.concentration, params_.disc_gap, params_.wall_clearance * a});
  // The free space holds the fluid at rho0 (fluid_filling.hpp).
  FluidLattice fluid{d.columns, {}};
  if (params_.fill_voids) {
    fluid = fluid_at_rest_density(system_.box, d.columns, d.spacing, d.ring_radius, centres);
  } else {
    fluid.sites = free_lattice_sites(system_.box, lattice.fluid, d.ring_radius + params_.fluid_exclusion * a, centres);
  }
  if (params_.fluid_start == FluidStart::random) {
    // The disordered start (README "Disordered start"): the pure fluid's lattice melted by
    // hard-disc Monte Carlo; the random velocities of the equilibration come after it.
    if (!centres.empty()) throw Error("fluid_start: random is made for the pure fluid only (concentration 0)");
    fluid.sites = melt_fluid(system_.box, std::move(fluid.sites), random_start_diameter * d.spacing,
                             random_start_sweeps, system_.random)
                      .sites;
  }
  fluid_columns_ = fluid.columns;
  const auto& kept = fluid.sites;
  std::int32_t tag = 0;
  for (const auto& site : kept) system_.particles.add(site.x, site.y, Kind::fluid, -1, tag++);
  for (const auto& site : lattice.walls) system_.particles.add(site.x, site.y, Kind::wall, -1, tag++);

  engine::add_discs(system_, centres, params_.density_ratio);
  if (params_.fixed_discs && system_.discs) {
    fixed_.emplace();
    fixed_->hold(*system_.discs);
  }
  // Eq. (5): rho_s; the body force is renormalised so that rho_s g = rho0 g0 (§2).
  engine::set_density_and_body_force(system_);

  // One list for all classes: the kernel support and the cut-off of (6) are both a_cut.
  system_.list = particles::VerletList(std::max(d.cutoff, std::sqrt(disc_law_.cutoff2())), params_.skin * a, 4);
  system_.list.setup(system_.box);  // these two throw if the box is narrower than 3 interaction ranges
  system_.sort_grid.setup(system_.box, system_.list.cutoff() + system_.list.skin());
  rebuild_list(true);
  ux_ = system_.particles.vx;
  uy_ = system_.particles.vy;
  if (!params_.equilibrate) {
    // No equilibration: rho_ref such that the perfect lattice is at the target pressure.
    eos_.set_reference_density(d.fluid_density);
    compute_fields();
    double mean = 0.0, n = 0.0;
    for (std::size_t i = 0; i < system_.particles.size(); ++i) {
      if (system_.particles.kind[i] == Kind::fluid) {
        mean += density_[i];
        n += 1.0;
      }
    }
    mean /= n;
    const double target = params_.target_pressure * eos_.bulk_modulus();
    eos_.set_reference_density(mean / std::pow(1.0 + target / eos_.coefficient(), 1.0 / params_.gamma));
    if (params_.initial_flow) set_poiseuille_velocities();
    ux_ = system_.particles.vx;
    uy_ = system_.particles.vy;
    compute_forces();
    report_.done = true;
    report_.reference_density = eos_.reference_density() / d.fluid_density;
  }
}

// f() on every thread of one parallel region of the run's thread count, whose barriers
// are the team's own (particles::TeamBarrier: a short spin, then sleep) when the team has
// the size asked for (else OpenMP barriers).
void SphSimulation::in_team(const std::function<void()>& f) {
  const int threads = thread_count(params_);
  if (barrier_size_ != threads) {
    barrier_.emplace(threads);
    barrier_size_ = threads;
  }
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    if (omp_get_num_threads() == threads) {
      const particles::TeamBarrierScope scope(*barrier_);
      f();
    } else {
      f();
    }
  }
}

void SphSimulation::ensure_buffers() {
  const int chunks = thread_count(params_);
  const std::size_t n = system_.particles.size();
  if (forces_.chunks() != chunks || forces_.size() != n) forces_.reset(n, chunks);
  if (density_acc_.chunks() != chunks || density_acc_.size() != n) density_acc_.reset(n, 1, chunks);
  if (wall_acc_.chunks() != chunks || wall_acc_.size() != n) wall_acc_.reset(n, 2, chunks);
  density_.resize(n);
  pressure_.resize(n);
  pressure_term_.resize(n);
  ux_.resize(n);
  uy_.resize(n);
  if (no_slip_) {
    if (boundary_acc_.chunks() != chunks || boundary_acc_.size() != n) boundary_acc_.reset(n, chunks);
    gvx_.resize(n);
    gvy_.resize(n);
  }
  engine::ensure_buffers(system_);
}

void SphSimulation::rebuild_list(bool sort) {
  in_team([&] { rebuild_team(sort); });
}

// Called by every thread of the team; ends with a barrier. The re-sort is the stable
// counting sort of system_.sort_grid (the order spatial_order() gives), the list is built from
// its cells.
void SphSimulation::rebuild_team(bool sort) {
  auto& p = system_.particles;
  const int chunks = thread_count(params_);
  if (sort) engine::sort_team(system_);
  const auto* kind = p.kind.data();  // after the permutation (it swaps the arrays)
  const auto* body = p.body.data();
  auto classify = [kind, body](std::size_t i, std::size_t j) -> int {
    const Kind ki = kind[i], kj = kind[j];
    if (ki == Kind::member || kj == Kind::member) {
      if (ki == Kind::member && kj == Kind::member) return body[i] == body[j] ? -1 : member_member;
      return with_member;
    }
    if (ki == Kind::wall && kj == Kind::wall) return -1;
    return ki == Kind::fluid && kj == Kind::fluid ? fluid_fluid : fluid_wall;
  };
  system_.list.build_team(system_.box, p.x, p.y, classify, chunks, sort ? &system_.sort_grid : nullptr);
  engine::count_pairs_team(system_);
}

void SphSimulation::compute_fields() {
  ensure_buffers();
  const double g = report_.done ? system_.body_force : 0.0;
  in_team([&] { fields_team(g); });
}

// Phases 1-3. Chunk c of the density and wall passes zeroes and fills buffer c (the same
// thread), the per-particle loops take the particles in the fixed chunks of chunk_range;
// all sums in chunk order (the same arithmetic as one buffer per chunk reduced 0, 1, ...).
void SphSimulation::fields_team(double g) {
  auto& p = system_.particles;
  const std::size_t n = p.size();
  const int chunks = thread_count(params_);
  const ChannelImage image{system_.box};
  const double m = derived_.mass;
  const double* x = p.x.data();
  const double* y = p.y.data();
  const Kind* kind = p.kind.data();
  particles::for_own_chunks(chunks, [&](int t) {
    std::fill_n(density_acc_.data(t, 0), n, 0.0);
    if (!no_slip_) {  // the wall sums of 3 (no-slip: boundary_acc_, zeroed there)
      std::fill_n(wall_acc_.data(t, 0), n, 0.0);
      std::fill_n(wall_acc_.data(t, 1), n, 0.0);
    }
  });
  // 1. Density by summation (self term included): fluid-fluid both ends; fluid-wall and
  //    fluid-member: the fluid end (walls get theirs in 3; members have none).
  add_density_team<DensitySides::both>(system_.list.pairs(fluid_fluid), image, x, y, kind, law_.kernel, m, density_acc_, 0);
  add_density_team<DensitySides::fluid_only>(system_.list.pairs(fluid_wall), image, x, y, kind, law_.kernel, m,
                                             density_acc_, 0);
  add_density_team<DensitySides::fluid_only>(system_.list.pairs(with_member), image, x, y, kind, law_.kernel, m,
                                             density_acc_, 0);
  particles::team_barrier();
  // 2. Equation of state (fluid).
  const double self = m * law_.kernel.self_value();
  particles::for_own_chunks(chunks, [&](int c) {
    const auto [first, last] = particles::chunk_range(n, c, chunks);
    for (std::size_t i = first; i < last; ++i) {
      double rho = density_acc_.data(0, 0)[i];
      for (int t = 1; t < chunks; ++t) rho += density_acc_.data(t, 0)[i];
      if (kind[i] != Kind::fluid) {
        density_[i] = rho;
        pressure_[i] = pressure_term_[i] = 0.0;  // walls: set in 3; members: none
        continue;
      }
      rho += self;
      density_[i] = rho;
      pressure_[i] = eos_.pressure(rho);
      pressure_term_[i] = pressure_[i] / (rho * rho);
    }
  });
  particles::team_barrier();
  if (no_slip_) {
    boundary_fields_team(g);
    return;
  }
  // 3. Wall particles: pressure extrapolated from the fluid (Shepard average), density
  //    from the inverse EOS.
  add_wall_sums_team(system_.list.pairs(fluid_wall), image, x, y, kind, pressure_.data(), law_.kernel, wall_acc_);
  particles::team_barrier();
  particles::for_own_chunks(chunks, [&](int c) {
    const auto [first, last] = particles::chunk_range(n, c, chunks);
    for (std::size_t i = first; i < last; ++i) {
      if (kind[i] != Kind::wall) continue;
      double weight = wall_acc_.data(0, 0)[i], weighted = wall_acc_.data(0, 1)[i];
      for (int t = 1; t < chunks; ++t) {
        weight += wall_acc_.data(t, 0)[i];
        weighted += wall_acc_.data(t, 1)[i];
      }
      const double pw = weight > 0 ? weighted / weight : 0.0;
      pressure_[i] = pw;
      density_[i] = eos_.density(pw);
      pressure_term_[i] = pw / (density_[i] * density_[i]);
    }
  });
  particles::team_barrier();
}

// Phase 3 with solid_boundary: no-slip (solid_boundary.hpp): the boundary sums over the
// fluid-wall and fluid-member pairs, then for every wall and member particle p_b, rho_b,
// P_b and the ghost velocity u^_b = 2 u_b - u~_b; fluid particles keep u^ = u. The
// acceleration a_b of a member is its disc's from the last force evaluation,
// F/m_p + g + (T/Theta) e_z x r - omega^2 r (walls: 0). Ends with a barrier.
void SphSimulation::boundary_fields_team(double g) {
  auto& p = system_.particles;
  const std::size_t n = p.size();
  const int chunks = thread_count(params_);
  const ChannelImage image{system_.box};
  const Kind* kind = p.kind.data();
  particles::for_own_chunks(chunks, [&](int t) { boundary_acc_.zero(t); });
  particles::team_barrier();
  for (const int cls : {int(fluid_wall), int(with_member)}) {
    add_boundary_sums_team(system_.list.pairs(cls), image, p.x.data(), p.y.data(), kind, pressure_.data(),
                           density_.data(), ux_.data(), uy_.data(), law_.kernel, boundary_acc_);
  }
  particles::team_barrier();
  const rigid::RigidDiscs* discs = system_.discs ? &*system_.discs : nullptr;
  // rho(0), for the boundary particles without fluid pressure (no fluid neighbour, or
  // p_b clamped at 0): the same function of the same argument (-0 and +0 give 1 + p/B =
  // 1 alike), evaluated once instead of one pow per such particle.
  const double density_at_zero = eos_.density(0.0);
  particles::for_own_chunks(chunks, [&](int c) {
    const auto [first, last] = particles::chunk_range(n, c, chunks);
    double sum[boundary_fields];
    for (std::size_t i = first; i < last; ++i) {
      if (kind[i] == Kind::fluid) {
        gvx_[i] = ux_[i];
        gvy_[i] = uy_[i];
        continue;
      }
      for (int field = 0; field < boundary_fields; ++field) {
        sum[field] = boundary_acc_.row(0, i)[field];
        for (int t = 1; t < chunks; ++t) sum[field] += boundary_acc_.row(t, i)[field];
      }
      double ax = 0.0, ay = 0.0;  // the solid's acceleration at b (walls: at rest)
      if (kind[i] == Kind::member && discs && !fixed_) {  // a held disc does not accelerate
        const auto d = static_cast<std::size_t>(p.body[i]);
        const double rx = system_.box.minimum_image(p.x[i] - discs->x[d]), ry = p.y[i] - discs->y[d];
        const double alpha = discs->torque[d] / discs->shape().inertia, w2 = discs->omega[d] * discs->omega[d];
        ax = discs->fx[d] / discs->shape().mass + g - alpha * ry - w2 * rx;
        ay = discs->fy[d] / discs->shape().mass + alpha * rx - w2 * ry;
      }
      double pb = 0.0;
      if (sum[bnd_weight] > 0.0) {
        pb = (sum[bnd_pressure] + (g - ax) * sum[bnd_rho_rx] - ay * sum[bnd_rho_ry]) / sum[bnd_weight];
        // No tension at a solid (README): a boundary particle never pulls the fluid.
        pb = std::max(pb, 0.0);
        gvx_[i] = 2.0 * ux_[i] - sum[bnd_ux] / sum[bnd_weight];
        gvy_[i] = 2.0 * uy_[i] - sum[bnd_uy] / sum[bnd_weight];
      } else {
        gvx_[i] = ux_[i];
        gvy_[i] = uy_[i];
      }
      pressure_[i] = pb;
      density_[i] = pb == 0.0 ? density_at_zero : eos_.density(pb);
      pressure_term_[i] = pb / (density_[i] * density_[i]);
    }
  });
  particles::team_barrier();
}

// Phase 4 into buffer t of forces_ (chunk t of every pass on the same thread, the passes
// in the order fluid, wall, disc, contact). The caller places the barrier.
void SphSimulation::pair_forces_team() {
  auto& p = system_.particles;
  const std::size_t n = p.size();
  const int chunks = thread_count(params_);
  const ChannelImage image{system_.box};
  particles::for_own_chunks(chunks, [&](int t) {
    std::fill_n(forces_.fx(t), n, 0.0);
    std::fill_n(forces_.fy(t), n, 0.0);
  });
  const FluidView view{p.x.data(), p.y.data(), ux_.data(), uy_.data(), density_.data(), pressure_term_.data()};
  add_fluid_forces_team(system_.list.pairs(fluid_fluid), image, view, law_, forces_);
  if (no_slip_) {
    // Fluid-wall and fluid-member: the SPH pair with the boundary values, on both ends;
    // wall-member and member-member (other discs): eq. (6) truncated at r = a.
    const BoundaryView bview{view, gvx_.data(), gvy_.data()};
    add_boundary_forces_team(system_.list.pairs(fluid_wall), image, bview, p.kind.data(), law_, contact_law_, forces_);
    if (system_.discs) {
      add_boundary_forces_team(system_.list.pairs(with_member), image, bview, p.kind.data(), law_, contact_law_,
                               forces_);
      const auto& contacts = system_.list.pairs(member_member);
      particles::for_own_chunks(chunks, [&](int t) {
        if (contacts.pair_count() > 0) {
          particles::add_chunk_forces(contacts, t, chunks, system_.box, p.x.data(), p.y.data(), contact_law_,
                                      forces_.fx(t), forces_.fy(t));
        }
      });
    }
    return;
  }
  add_wall_forces_team(system_.list.pairs(fluid_wall), image, view, p.kind.data(), walls_, law_, forces_);
  if (system_.discs) {
    const auto& members = system_.list.pairs(with_member);
    const auto& contacts = system_.list.pairs(member_member);
    particles::for_own_chunks(chunks, [&](int t) {
      if (members.pair_count() > 0 && disc_law_repulsive_) {
        particles::add_chunk_forces(members, t, chunks, system_.box, p.x.data(), p.y.data(), contact_law_, forces_.fx(t),
                                    forces_.fy(t));
      } else if (members.pair_count() > 0) {
        particles::add_chunk_forces(members, t, chunks, system_.box, p.x.data(), p.y.data(), disc_law_, forces_.fx(t),
                                    forces_.fy(t));
      }
      if (contacts.pair_count() > 0) {
        particles::add_chunk_forces(contacts, t, chunks, system_.box, p.x.data(), p.y.data(), contact_law_, forces_.fx(t),
                                    forces_.fy(t));
      }
    });
  }
}

void SphSimulation::compute_forces() {
  auto& p = system_.particles;
  ensure_buffers();
  const int threads = thread_count(params_);
  const double g = report_.done ? system_.body_force : 0.0;
  in_team([&] {
    fields_team(g);
    pair_forces_team();
    particles::team_barrier();
    particles::for_own_chunks(threads, [&](int c) {
      const auto [first, last] = particles::chunk_range(p.size(), c, threads);
      for (std::size_t i = first; i < last; ++i) {
        forces_.reduce_one(i, p.fx[i], p.fy[i]);
        // Frozen walls take no force (their reaction goes into the walls, as in PD).
        if (p.kind[i] == Kind::wall) p.fx[i] = p.fy[i] = 0.0;
      }
    });
  });
  if (system_.discs) system_.discs->gather_forces(p);
}

// The SPH force model of the leap-frog step (engine/leapfrog.hpp): the velocity of S_ij,
// phases 1-3 (density, EOS, wall extrapolation), phase 4 (pair forces); frozen walls take
// no force (their reaction goes into the walls, as in PD).
struct SphForceModel {
  SphSimulation& sph;
  static constexpr bool packs_positions = false;
  double* packed() { return nullptr; }
  void rebuild_team(bool sort) { sph.rebuild_team(sort); }
  void forces_team(double g) {
    // Held discs (fixed_discs.hpp) back to their place and at rest before any force is evaluated.
    if (sph.fixed_) particles::team_single([&] { sph.fixed_->restore(*sph.system_.discs, sph.system_.particles); });
    // v(t + dt) ~ v(t + dt/2) + (F/m + g) dt/2 for S_ij, or the half-step velocity itself
    // (README); walls: 0; members: the rigid-body velocity (unused by eq. 6).
    auto& p = sph.system_.particles;
    const int chunks = sph.system_.threads;
    const double inv_m = 1.0 / sph.derived_.mass;
    const double w = sph.params_.extrapolate_velocity ? 0.5 * sph.derived_.time_step : 0.0;
    particles::for_own_chunks(chunks, [&](int c) {
      const auto [first, last] = particles::chunk_range(p.size(), c, chunks);
      for (std::size_t i = first; i < last; ++i) {
        if (p.kind[i] == Kind::fluid) {
          sph.ux_[i] = p.vx[i] + (p.fx[i] * inv_m + g) * w;
          sph.uy_[i] = p.vy[i] + p.fy[i] * inv_m * w;
        } else {
          sph.ux_[i] = p.vx[i];
          sph.uy_[i] = p.vy[i];
        }
      }
    });
    sph.fields_team(g);  // its barriers also publish ux_, uy_ to the force pass
    sph.pair_forces_team();
  }
  void reduce(std::size_t i, double& fx, double& fy) {
    sph.forces_.reduce_one(i, fx, fy);
    if (sph.system_.particles.kind[i] == Kind::wall) fx = fy = 0.0;  // frozen walls take no force
  }
  void after_kick(int) {}
  bool barrier_after_kick() const { return false; }
  void end_team(double dt) {
    // Held discs: the force and torque of this step recorded (not during the equilibration),
    // the second kick's velocities undone.
    if (sph.fixed_) {
      particles::team_single([&] {
        auto& discs = *sph.system_.discs;
        if (sph.report_.done) sph.fixed_->record(discs, dt);
        sph.fixed_->restore(discs, sph.system_.particles);
      });
    }
  }
};

void SphSimulation::step_team(double g) {
  SphForceModel model{*this};
  engine::leapfrog_step_team(system_, model, g);
}

void SphSimulation::step(double g) {
  ensure_buffers();
  in_team([&] { step_team(g); });
}

void SphSimulation::advance(std::int64_t steps) {
  ensure_ready();
  if (steps <= 0) return;
  ensure_buffers();
  in_team([&] {
    for (std::int64_t s = 0; s < steps; ++s) step_team(system_.body_force);
  });
  system_.step += steps;
}

void SphSimulation::refresh() {
  if (system_.discs) system_.discs->place_members(system_.particles);
  rebuild_list(true);
  ux_ = system_.particles.vx;
  uy_ = system_.particles.vy;
  compute_forces();
}

void SphSimulation::ensure_ready() const {
  // Lazy equilibration: the object is never const at its origin (the driver owns it
  // through a non-const pointer), so removing const here is well-defined.
  if (!report_.done) const_cast<SphSimulation*>(this)->prepare();
}

void SphSimulation::prepare() {
  if (!report_.done) equilibrate();
}

// ---------------------------------------------------------------------------- measurements
double SphSimulation::kinetic_energy() const { return engine::kinetic_energy(system_); }

double SphSimulation::potential_energy() const {
  // Internal energy of the barotropic fluid, u(rho) = int_rho_ref^rho p/rho'^2 drho'
  //   = B [ (rho^(g-1) - rho_ref^(g-1)) / ((g-1) rho_ref^g) + 1/rho - 1/rho_ref ],
  // summed as m u(rho_i); plus the core and eq. (6) pair energies.
  const auto& p = system_.particles;
  const double b = eos_.coefficient(), rr = eos_.reference_density();
  const double g = params_.gamma;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    const double rho = density_[i];
    e += b * ((std::pow(rho / rr, g - 1.0) - 1.0) / ((g - 1.0) * rr) + 1.0 / rho - 1.0 / rr);
  }
  e *= derived_.mass;
  const int threads = thread_count(params_);
  e += particles::pair_energy(system_.list, fluid_fluid, system_.box, p.x, p.y, law_.core, threads);
  e += particles::pair_energy(system_.list, fluid_wall, system_.box, p.x, p.y, law_.core, threads);
  if (system_.discs && no_slip_) {
    // No eq. (6) between fluid and discs: the core (the wall-member pairs, rare, are
    // counted with the core too: a diagnostic only).
    e += particles::pair_energy(system_.list, with_member, system_.box, p.x, p.y, law_.core, threads);
    e += particles::pair_energy(system_.list, member_member, system_.box, p.x, p.y, contact_law_, threads);
  } else if (system_.discs) {
    e += disc_law_repulsive_ ? particles::pair_energy(system_.list, with_member, system_.box, p.x, p.y, contact_law_, threads)
                             : particles::pair_energy(system_.list, with_member, system_.box, p.x, p.y, disc_law_, threads);
    e += particles::pair_energy(system_.list, member_member, system_.box, p.x, p.y, contact_law_, threads);
  }
  return e;
}

std::array<double, 2> SphSimulation::wall_reaction() const {
  const auto& p = system_.particles;
  std::array<double, 2> total{0.0, 0.0};
  if (forces_.size() != p.size()) return total;
  const auto& acc = forces_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::wall) continue;
    for (int t = 0; t < acc.chunks(); ++t) {
      total[0] += acc.fx(t)[i];
      total[1] += acc.fy(t)[i];
    }
  }
  return total;
}

// T with bins of 5 a across the channel (README: "Temperature bins").
channel::Sample SphSimulation::sample() const {
  ensure_ready();
  return engine::measure_sample(system_, potential_energy(), 5.0 * derived_.distance);
}

void SphSimulation::add_to_profile(channel::ProfileBins& bins) const {
  ensure_ready();
  engine::add_to_profile(system_, bins);
}

channel::ChannelConstants SphSimulation::constants() const {
  return engine::channel_constants(system_, model_viscosity());
}

channel::Snapshot SphSimulation::snapshot() const {
  ensure_ready();
  return engine::snapshot(system_);
}

void SphSimulation::check_health() const {
  const std::string at = "SPH blow-up at " + step_text();
  // Density limits relative to rho0 (rho_ref moves by up to 20% during the equilibration).
  const double rho0 = derived_.fluid_density;
  engine::check_fluid(
      system_, at, "position, velocity or density", [&](std::size_t i) { return std::isfinite(density_[i]); },
      [&](std::size_t i, const std::string& who) {
        // 1.8 rho0 is a pressure of 60 K: far beyond any squeeze of a particle between discs.
        if (!(density_[i] > 0.5 * rho0 && density_[i] < 1.8 * rho0)) {
          throw Error(who + " has density " + std::to_string(density_[i] / rho0) +
                      " rho0 (allowed (0.5, 1.8)): the fluid is tearing apart or collapsing");
        }
      });
  engine::check_discs(system_, at);
}

}  // namespace suspension::sph
