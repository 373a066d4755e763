// The PD channel simulation (see particle_dynamics.hpp): construction of the initial
// state (§2), the leap-frog step, measurements, health checks and checkpoints.
#include <suspension/common/error.hpp>
#include <suspension/particles/cell_grid.hpp>
#include <suspension/particles/checkpoint.hpp>
#include <suspension/particles/channel_lattice.hpp>
#include <suspension/pd/particle_dynamics.hpp>
#include <suspension/rigid/checkpoint.hpp>
#include <suspension/rigid/placement.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace suspension::pd {

using particles::Kind;

namespace {
int thread_count(const Parameters& p) { return p.threads < 1 ? 1 : p.threads; }

std::string step_text(std::int64_t step) { return "step " + std::to_string(step); }

// Pair classes: 0 = eq. (6) (fluid with anything, disc member with wall), 1 = the
// repulsive disc-disc law; frozen pairs (wall-wall) and same-disc pairs do not interact.
struct PairClasses {
  const Kind* kind;
  const std::int32_t* body;
  int operator()(std::size_t i, std::size_t j) const {
    if (kind[i] == Kind::wall && kind[j] == Kind::wall) return -1;
    if (kind[i] == Kind::member && kind[j] == Kind::member) return body[i] == body[j] ? -1 : 1;
    return 0;
  }
  // A fluid particle's pairs are all of class 0.
  int row_class(std::size_t i) const { return kind[i] == Kind::fluid ? 0 : -1; }
};
}  // namespace

ParticleDynamics::ParticleDynamics(const Parameters& params)
    : params_(params),
      derived_(derive(params)),
      fluid_law_(SplinePair::make(derived_.distance, derived_.force, params.cutoff_ratio)),
      contact_law_(RepulsivePair::make(derived_.distance, derived_.force)),
      random_(params.seed) {
  build_initial_state();
}

void ParticleDynamics::build_initial_state() {
  const Derived& d = derived_;
  const double a = d.distance;
  const auto lattice = particles::make_channel_lattice(d.columns, d.spacing, params_.wall_rows);
  box_ = lattice.box;

  // Discs first: the fluid lattice sites they cover are removed.
  std::vector<rigid::DiscCentre> centres;
  if (d.discs > 0) {
    rigid::PlacementRule rule;
    rule.radius = d.ring_radius;  // gaps and clearances between the member rings
    rule.gap = params_.disc_gap * a;
    // The clearance is measured from the innermost wall row (y = -a0/2, L + a0/2), the
    // placement rule from the planes y = 0 and y = L.
    rule.wall_clearance = params_.wall_clearance * a - 0.5 * d.spacing;
    const auto count = static_cast<std::size_t>(d.discs);
    centres = rigid::place_discs(params_.placement, params_.concentration, box_, count, rule, random_);
  }
  // Fluid sites displaced by the discs. A disc excludes the fluid from its effective
  // area pi (R + delta a0)^2, delta = 1/2 (`fluid_exclusion`): its surface lies half a
  // lattice spacing outside the ring centres, as the walls' surface lies half a spacing
  // from their first row (the fluid area of the channel starts at y = 0). So that the
  // fluid keeps the pure fluid's density, exactly as many sites as that area holds are
  // removed, those nearest to a disc surface first (all sites inside a ring go first).
  std::vector<char> removed(lattice.fluid.size(), 0);
  if (!centres.empty()) {
    std::vector<std::pair<double, std::size_t>> depth;  // (distance to the nearest disc surface, site)
    for (std::size_t k = 0; k < lattice.fluid.size(); ++k) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& c : centres) {
        const double dx = box_.minimum_image(lattice.fluid[k].x - c.x), dy = lattice.fluid[k].y - c.y;
        nearest = std::min(nearest, std::sqrt(dx * dx + dy * dy) - d.ring_radius);
      }
      if (nearest < 3.0 * a) depth.emplace_back(nearest, k);
    }
    std::sort(depth.begin(), depth.end());  // ties broken by the site index: deterministic
    const double effective = d.ring_radius + params_.fluid_exclusion * d.spacing;
    const auto target = static_cast<std::size_t>(std::llround(
        static_cast<double>(centres.size()) * std::numbers::pi * effective * effective / (d.spacing * d.spacing)));
    for (std::size_t k = 0; k < std::min(target, depth.size()); ++k) removed[depth[k].second] = 1;
  }
  std::int32_t tag = 0;
  for (std::size_t k = 0; k < lattice.fluid.size(); ++k) {
    if (!removed[k]) particles_.add(lattice.fluid[k].x, lattice.fluid[k].y, Kind::fluid, -1, tag++);
  }
  for (const auto& site : lattice.walls) particles_.add(site.x, site.y, Kind::wall, -1, tag++);
  if (!centres.empty()) {
    discs_.emplace(rigid::make_disc_shape(d.radius, a, params_.density_ratio * d.fluid_density,
                                          d.ring_radius - d.radius));
    for (const auto& c : centres) discs_->add(c.x, c.y, random_.uniform(0.0, 2 * std::numbers::pi), 0, 0, 0);
    discs_->add_members(particles_);
  }
  if (params_.thermostat_on) {
    StripThermostat::Params tp;
    tp.width = params_.strip_width * a;
    tp.time_constant = params_.time_constant * d.time_unit;
    tp.temperature = d.temperature;
    tp.mass = d.mass;
    tp.length = d.length;
    thermostat_.emplace(tp);
  }
  list_ = particles::VerletList(d.cutoff, params_.skin * a, discs_ ? 2 : 1);
  list_.setup(box_);  // these two throw if the box is narrower than 3 interaction ranges
  sort_grid_.setup(box_, list_.cutoff() + list_.skin());
  rebuild_list(true);
  if (discs_) relax_fluid();

  // Eq. (5): rho_s; the body force is renormalised so that rho_s g = rho_f g0 (§2).
  const auto fluid_count = static_cast<double>(particles_.count(Kind::fluid));
  const double disc_mass = discs_ ? discs_->shape().mass * static_cast<double>(discs_->count()) : 0.0;
  density_ = (d.mass * fluid_count + disc_mass) / (d.length * d.length);
  body_force_ = d.reference_body_force * d.fluid_density / density_;

  // Initial velocities: Poiseuille profile of the pure fluid plus random velocities of
  // amplitude v0 in a uniformly random direction (fluid only), zero net random momentum.
  const double drive = params_.initial_flow ? d.fluid_density * d.reference_body_force : 0.0;
  const double curvature = drive > 0 ? drive / (2.0 * d.initial_viscosity) : 0.0;  // u = curvature y (L - y)
  auto profile = [&](double yy) { return curvature * yy * (d.length - yy); };
  const double v0 = params_.random_velocity * d.sound_speed;
  std::vector<double> rx, ry;
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (particles_.kind[i] != Kind::fluid) continue;
    const double theta = random_.uniform(0.0, 2 * std::numbers::pi);
    rx.push_back(v0 * std::cos(theta));
    ry.push_back(v0 * std::sin(theta));
    mx += rx.back();
    my += ry.back();
  }
  if (!rx.empty()) {
    mx /= static_cast<double>(rx.size());
    my /= static_cast<double>(ry.size());
  }
  std::size_t k = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (particles_.kind[i] != Kind::fluid) continue;
    particles_.vx[i] = profile(particles_.y[i]) + rx[k] - mx;
    particles_.vy[i] = ry[k] - my;
    ++k;
  }
  if (discs_) {
    for (std::size_t n = 0; n < discs_->count(); ++n) {
      discs_->vx[n] = profile(discs_->y[n]);
      discs_->omega[n] = -0.5 * curvature * (d.length - 2.0 * discs_->y[n]);  // half the vorticity
    }
    discs_->place_members(particles_);
  }
  compute_forces();
}

// The square lattice does not fit a circle: after the removal some fluid sites lie
// closer than a to ring particles (down to ~a0/2, where (6) is ~8000 f). Steepest descent
// on the fluid positions only (discs and walls fixed): all fluid particles move along
// their forces, scaled so that the largest force moves its particle by 0.02 a, until no
// fluid particle feels more than 5 f (the force of (6) at r = 0.85 a). A site that cannot
// get away from a ring (in a gap narrower than a fluid layer, e.g. between the discs of
// the c = 0.6 lattice at N = 1e4) stays closer than 0.75 a to it: every 100 iterations such
// sites are removed (their count is kept in relaxation_, README). At most 5000 iterations.
void ParticleDynamics::relax_fluid() {
  auto& p = particles_;
  const double a = derived_.distance;
  const double cap = 0.02 * a, tolerance = 5.0 * derived_.force, closest = 0.75 * a;
  const double skin2 = 0.25 * list_.skin() * list_.skin();
  relaxation_ = {};
  auto remove_trapped = [&] {
    std::vector<char> trapped(p.size(), 0);
    list_.for_each_pair(0, box_, p.x, p.y, [&](std::size_t i, std::size_t j, double, double, double r2) {
      if (r2 >= closest * closest) return;
      if (p.kind[i] == Kind::fluid && p.kind[j] == Kind::member) trapped[i] = 1;
      if (p.kind[j] == Kind::fluid && p.kind[i] == Kind::member) trapped[j] = 1;
    });
    const auto count = static_cast<std::size_t>(std::count(trapped.begin(), trapped.end(), 1));
    if (count == 0) return;
    std::vector<std::int32_t> keep;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!trapped[i]) keep.push_back(static_cast<std::int32_t>(i));
    }
    p.permute(keep);
    discs_->index_members(p);
    rebuild_list(true);
    relaxation_.removed += count;
  };
  for (int iteration = 0; iteration < 5000; ++iteration) {
    if (iteration > 0 && iteration % 100 == 0) remove_trapped();
    compute_forces();
    double worst2 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] == Kind::fluid) worst2 = std::max(worst2, p.fx[i] * p.fx[i] + p.fy[i] * p.fy[i]);
    }
    relaxation_.iterations = iteration;
    relaxation_.final_force = std::sqrt(worst2);
    if (iteration == 0) relaxation_.initial_force = relaxation_.final_force;
    if (worst2 < tolerance * tolerance) break;
    const double scale = cap / std::sqrt(worst2);
    double moved2 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != Kind::fluid) continue;
      p.x[i] += scale * p.fx[i];
      p.y[i] += scale * p.fy[i];
      const double dx = p.x[i] - list_.build_x()[i], dy = p.y[i] - list_.build_y()[i];
      moved2 = std::max(moved2, dx * dx + dy * dy);
    }
    if (moved2 > skin2) rebuild_list(true);
  }
  remove_trapped();
}

void ParticleDynamics::ensure_buffers() {
  const int threads = thread_count(params_);
  const std::size_t n = particles_.size();
  if (forces_.chunks() != threads || forces_.size() != n) forces_.reset(n, threads);
  xy_.resize(2 * n);
  if (moved_.size() != static_cast<std::size_t>(threads)) moved_.assign(static_cast<std::size_t>(threads), {});
  if (thermostat_) thermostat_->prepare(threads);
}

void ParticleDynamics::rebuild_list(bool sort) {
  ensure_buffers();
  const int threads = thread_count(params_);
#pragma omp parallel num_threads(threads) if (threads > 1)
  rebuild_team(sort);
}

// Called by every thread of the team; ends with a barrier.
void ParticleDynamics::rebuild_team(bool sort) {
  auto& p = particles_;
  const int chunks = thread_count(params_);
  if (sort) {
    if (discs_) {
      particles::team_single([&] {
        discs_->wrap(box_);
        discs_->place_members(p);
      });
    }
    particles::for_own_chunks(chunks, [&](int c) {
      const auto [first, last] = particles::chunk_range(p.size(), c, chunks);
      for (std::size_t i = first; i < last; ++i) {
        if (p.kind[i] == Kind::fluid) p.x[i] = box_.wrap(p.x[i]);
      }
    });
    particles::team_barrier();
    sort_grid_.bin_team(p.x, p.y, chunks);
    p.permute_team(sort_grid_.sorted(), scratch_, chunks);
    particles::for_own_chunks(chunks, [&](int c) {
      const auto [first, last] = particles::chunk_range(p.size(), c, chunks);
      pack_positions(first, last);  // read by the pair loop after the list build's barrier
    });
    if (discs_) {
      particles::team_single([&] { discs_->index_members(p); });
    }
  }
  const PairClasses classify{p.kind.data(), p.body.data()};
  // After the sort the particles are in the cell order of sort_grid_: its bins are reused.
  list_.build_team(box_, p.x, p.y, classify, chunks, sort ? &sort_grid_ : nullptr);
  // The strip particles until the next rebuild are among those within skin/2 of it now.
  if (thermostat_) {
    particles::for_own_chunks(chunks, [&](int c) {
      thermostat_->select_candidates_team(p, p.x, box_, 0.5 * list_.skin(), c);
    });
  }
  particles::team_single([&] {
    ++stats_.rebuilds;
    stats_.pairs = 0;
    for (int c = 0; c < list_.classes(); ++c) stats_.pairs += list_.pairs(c).pair_count();
  });
}

void ParticleDynamics::pack_positions(std::size_t first, std::size_t last) {
  const auto& p = particles_;
  for (std::size_t i = first; i < last; ++i) {
    xy_[2 * i] = p.x[i];
    xy_[2 * i + 1] = p.y[i];
  }
}

void ParticleDynamics::compute_forces() {
  auto& p = particles_;
  ensure_buffers();
  const int threads = thread_count(params_);
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    particles::for_own_chunks(threads, [&](int c) {
      const auto [first, last] = particles::chunk_range(p.size(), c, threads);
      pack_positions(first, last);
    });
    particles::team_barrier();
    if (discs_) {
      particles::compute_packed_forces_team(list_, box_, xy_.data(), forces_, fluid_law_, contact_law_);
    } else {
      particles::compute_packed_forces_team(list_, box_, xy_.data(), forces_, fluid_law_);
    }
    particles::team_barrier();
    particles::for_own_chunks(threads, [&](int c) {
      const auto [first, last] = particles::chunk_range(p.size(), c, threads);
      for (std::size_t i = first; i < last; ++i) particles::touched_force(list_, forces_, i, p.fx[i], p.fy[i]);
    });
  }
  if (discs_) discs_->gather_forces(p);
}

// One leap-frog step in kick-drift-kick form, called by every thread of the team. The
// per-particle loops cut the particles into the same fixed chunks, so a thread works on
// the same particles from the thermostat scaling of one step to the displacement check of
// the next without a barrier in between. Barriers (pure fluid): after the displacement
// check (the rebuild decision and the pair loop need all positions), after the pair
// forces, after the thermostat's partial sums: three per step. Discs (at most a few
// hundred bodies) are integrated by one thread (omp single: one more barrier each).
void ParticleDynamics::step_team() {
  auto& p = particles_;
  const double dt = derived_.time_step, half = 0.5 * dt;
  const double inv_mass = 1.0 / derived_.mass, g = body_force_;
  const int chunks = thread_count(params_);
  const std::size_t n = p.size();

  // First half kick and drift. Discs first: their members' new positions enter the
  // displacement check below.
  if (discs_) {
    particles::team_single([&] {
      discs_->kick(half, g, 0.0);
      discs_->drift(dt);
      discs_->place_members(p);
    });
  }
  particles::for_own_chunks(chunks, [&](int c) {
    const auto [first, last] = particles::chunk_range(n, c, chunks);
    double* x = p.x.data();
    double* y = p.y.data();
    double* vx = p.vx.data();
    double* vy = p.vy.data();
    const double* fx = p.fx.data();
    const double* fy = p.fy.data();
    const Kind* kind = p.kind.data();
    const double* x0 = list_.build_x().data();
    const double* y0 = list_.build_y().data();
    double* xy = xy_.data();
    double moved2 = 0.0;
    for (std::size_t i = first; i < last; ++i) {
      if (kind[i] == Kind::fluid) {
        vx[i] += (fx[i] * inv_mass + g) * half;
        vy[i] += fy[i] * inv_mass * half;
        x[i] += vx[i] * dt;
        y[i] += vy[i] * dt;
      }
      xy[2 * i] = x[i];
      xy[2 * i + 1] = y[i];
      const double dx = x[i] - x0[i], dy = y[i] - y0[i];
      moved2 = std::max(moved2, dx * dx + dy * dy);
    }
    moved_[static_cast<std::size_t>(c)].value = moved2;
  });
  particles::team_barrier();
  double moved2 = 0.0;  // max is exact and order-independent: every thread gets the same
  for (const auto& m : moved_) moved2 = std::max(moved2, m.value);
  // Rebuild (and re-sort) when a particle may have crossed the skin (the same decision
  // on every thread).
  if (moved2 > 0.25 * list_.skin() * list_.skin()) rebuild_team(true);

  // Pair forces, then the reduction fused with the second half kick and the thermostat's
  // partial sums.
  if (discs_) {
    particles::compute_packed_forces_team(list_, box_, xy_.data(), forces_, fluid_law_, contact_law_);
  } else {
    particles::compute_packed_forces_team(list_, box_, xy_.data(), forces_, fluid_law_);
  }
  particles::team_barrier();
  particles::for_own_chunks(chunks, [&](int c) {
    const auto [first, last] = particles::chunk_range(n, c, chunks);
    double* vx = p.vx.data();
    double* vy = p.vy.data();
    double* fx = p.fx.data();
    double* fy = p.fy.data();
    const Kind* kind = p.kind.data();
    for (std::size_t i = first; i < last; ++i) {
      particles::touched_force(list_, forces_, i, fx[i], fy[i]);
      if (kind[i] == Kind::fluid) {
        vx[i] += (fx[i] * inv_mass + g) * half;
        vy[i] += fy[i] * inv_mass * half;
      }
    }
    if (thermostat_) thermostat_->partial_sums(p, box_, c);
  });
  if (discs_ || thermostat_) particles::team_barrier();
  if (discs_) {
    particles::team_single([&] {
      discs_->gather_forces(p);
      discs_->kick(half, g, 0.0);
      discs_->place_members(p);  // member velocities (positions unchanged)
    });
  }
  if (thermostat_) {
    particles::for_own_chunks(chunks, [&](int c) { thermostat_->scale(p, dt, c); });
  }
}

void ParticleDynamics::advance(std::int64_t steps) {
  if (steps <= 0) return;
  ensure_buffers();
  const int threads = thread_count(params_);
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    // The step's barriers: a short spin, then sleep (particles::TeamBarrier).
#pragma omp single
    barrier_.emplace(omp_get_num_threads());
    const particles::TeamBarrierScope scope(*barrier_);
    for (std::int64_t s = 0; s < steps; ++s) step_team();
  }
  step_ += steps;
}

void ParticleDynamics::refresh() {
  if (discs_) discs_->place_members(particles_);
  rebuild_list(true);
  compute_forces();
}

void ParticleDynamics::keep_fluid_if(const std::function<bool(double, double)>& keep) {
  auto& p = particles_;
  std::vector<std::int32_t> order;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid || keep(p.x[i], p.y[i])) order.push_back(static_cast<std::int32_t>(i));
  }
  p.permute(order);  // a selection is a permutation onto fewer elements
  double disc_mass = discs_ ? discs_->shape().mass * static_cast<double>(discs_->count()) : 0.0;
  density_ = (derived_.mass * static_cast<double>(p.count(Kind::fluid)) + disc_mass) /
             (derived_.length * derived_.length);
  body_force_ = derived_.reference_body_force * derived_.fluid_density / density_;
  if (discs_) discs_->index_members(p);
  refresh();
}

double ParticleDynamics::potential_energy() const {
  const auto& p = particles_;
  double e = particles::pair_energy(list_, 0, box_, p.x, p.y, fluid_law_, thread_count(params_));
  if (discs_) e += particles::pair_energy(list_, 1, box_, p.x, p.y, contact_law_, thread_count(params_));
  return e;
}

double ParticleDynamics::kinetic_energy() const {
  const auto& p = particles_;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == Kind::fluid) e += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
  }
  e *= 0.5 * derived_.mass;
  if (discs_) e += discs_->kinetic_energy();
  return e;
}

channel::Sample ParticleDynamics::sample() const {
  const auto& p = particles_;
  channel::Sample s;
  s.time = time();
  double px = 0.0, py = 0.0, fluid = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    px += p.vx[i];
    py += p.vy[i];
    fluid += 1.0;
  }
  px *= derived_.mass;
  py *= derived_.mass;
  double mass = derived_.mass * fluid;
  if (discs_) {
    px += discs_->momentum_x();
    py += discs_->momentum_y();
    mass += discs_->shape().mass * static_cast<double>(discs_->count());
  }
  s.momentum_x = px;
  s.momentum_y = py;
  s.v_av = mass > 0 ? px / mass : 0.0;
  s.kinetic_energy = kinetic_energy();
  s.potential_energy = potential_energy();
  const int bins = std::max(1, static_cast<int>(std::lround(derived_.length / (params_.strip_width * derived_.distance))));
  s.temperature = thermal_temperature(p, box_, box_.length, bins, derived_.length, derived_.mass);
  return s;
}

void ParticleDynamics::add_to_profile(channel::ProfileBins& bins) const {
  const auto& p = particles_;
  const int nb = std::max(1, bins.bins);
  const double length = derived_.length;
  std::vector<double> n(static_cast<std::size_t>(nb), 0.0), ux(n), uy(n);
  auto bin_of = [&](double yy) {
    return static_cast<std::size_t>(std::clamp(static_cast<int>(std::floor(yy / length * nb)), 0, nb - 1));
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    const auto b = bin_of(p.y[i]);
    n[b] += 1.0;
    ux[b] += p.vx[i];
    uy[b] += p.vy[i];
  }
  for (std::size_t b = 0; b < n.size(); ++b) {
    if (n[b] > 0) {
      ux[b] /= n[b];
      uy[b] /= n[b];
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    const auto b = bin_of(p.y[i]);
    const double dx = p.vx[i] - ux[b], dy = p.vy[i] - uy[b];
    // n/(n-1): the bin mean removed one velocity sample's worth of fluctuation.
    const double unbias = n[b] > 1 ? n[b] / (n[b] - 1.0) : 0.0;
    bins.add(p.y[i], p.vx[i], 0.5 * derived_.mass * (dx * dx + dy * dy) * unbias);
  }
}

channel::ChannelConstants ParticleDynamics::constants() const {
  channel::ChannelConstants c;
  c.length = derived_.length;
  c.body_force = body_force_;
  c.density = density_;
  c.fluid_mass = derived_.mass;
  c.sound_speed = derived_.sound_speed;
  c.time_unit = derived_.time_unit;
  c.reference_viscosity = 0.0;
  c.fluid_particles = static_cast<std::int64_t>(particles_.count(Kind::fluid));
  c.discs = discs_ ? static_cast<std::int64_t>(discs_->count()) : 0;
  c.particle_distance = derived_.distance;
  c.disc_radius = discs_ ? derived_.radius : 0.0;
  c.disc_ring_radius = discs_ ? discs_->shape().ring_radius : 0.0;
  return c;
}

channel::Snapshot ParticleDynamics::snapshot() const {
  const auto& p = particles_;
  channel::Snapshot s;
  s.length = derived_.length;
  s.x.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    s.x.push_back(box_.wrap(p.x[i]));
    s.y.push_back(p.y[i]);
    s.kind.push_back(static_cast<int>(p.kind[i]));
  }
  s.id = p.stable_ids(discs_ ? discs_->shape().members() : 0);
  if (discs_) {
    for (std::size_t n = 0; n < discs_->count(); ++n) {
      s.disc_x.push_back(box_.wrap(discs_->x[n]));
      s.disc_y.push_back(discs_->y[n]);
      s.disc_angle.push_back(discs_->angle[n]);
      s.disc_radius.push_back(discs_->shape().ring_radius);
    }
  }
  return s;
}

void ParticleDynamics::check_health() const {
  const auto& p = particles_;
  const double vmax = 5.0 * derived_.sound_speed;
  const double margin = derived_.distance;
  double kinetic = 0.0, mean_vx = 0.0, mobile = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
    if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(v2)) {
      throw Error("PD blow-up at " + step_text(step_) + ": fluid particle " + std::to_string(p.tag[i]) +
                  " has a non-finite position or velocity");
    }
    if (v2 > vmax * vmax) {
      throw Error("PD blow-up at " + step_text(step_) + ": fluid particle " + std::to_string(p.tag[i]) +
                  " moves at " + std::to_string(std::sqrt(v2) / derived_.sound_speed) +
                  " v_s (limit 5 v_s); the time step is too large or the state is broken");
    }
    if (p.y[i] < box_.y_min - margin || p.y[i] > box_.y_max + margin) {
      throw Error("PD blow-up at " + step_text(step_) + ": fluid particle " + std::to_string(p.tag[i]) +
                  " left the channel through a wall (y = " + std::to_string(p.y[i]) + ")");
    }
    kinetic += 0.5 * derived_.mass * v2;
    mean_vx += p.vx[i];
    mobile += 1.0;
  }
  // Runaway energy: 20 times the thermostat's target per particle. The kinetic energy
  // includes the mean flow; when the mean flow alone carries most of it the drive is too
  // strong for PD (a transonic channel, not a heated fluid), and the message says so.
  const double fa = derived_.force * derived_.distance;
  const double limit = 20.0 * params_.temperature * fa;
  if (mobile > 0 && kinetic / mobile > limit) {
    const double v_mean = mean_vx / mobile;
    const double flow = 0.5 * derived_.mass * v_mean * v_mean;  // a lower bound of the mean flow's share
    std::string cause = "; the time step is too large or the state is broken";
    if (flow > 0.5 * limit) {
      cause = "; the mean flow alone carries " + std::to_string(flow / fa) + " fa (mean velocity " +
              std::to_string(v_mean / derived_.sound_speed) +
              " v_s): the body force drives a transonic flow, lower body_force";
    }
    throw Error("PD blow-up at " + step_text(step_) + ": kinetic energy per fluid particle " +
                std::to_string(kinetic / mobile / fa) + " fa exceeds the runaway limit " +
                std::to_string(20.0 * params_.temperature) + " fa" + cause);
  }
  if (discs_) {
    const auto& d = *discs_;
    const double radius = d.shape().ring_radius;  // the member rings must not overlap
    for (std::size_t n = 0; n < d.count(); ++n) {
      if (!std::isfinite(d.x[n]) || !std::isfinite(d.y[n]) || !std::isfinite(d.vx[n]) ||
          !std::isfinite(d.vy[n]) || !std::isfinite(d.omega[n])) {
        throw Error("PD blow-up at " + step_text(step_) + ": disc " + std::to_string(n) +
                    " has a non-finite state");
      }
      if (d.y[n] < 0.0 || d.y[n] > derived_.length) {
        throw Error("PD blow-up at " + step_text(step_) + ": disc " + std::to_string(n) +
                    " entered a wall (centre y = " + std::to_string(d.y[n]) + ")");
      }
    }
    for (std::size_t m = 0; m < d.count(); ++m) {
      for (std::size_t n = m + 1; n < d.count(); ++n) {
        const double dx = box_.minimum_image(d.x[m] - d.x[n]), dy = d.y[m] - d.y[n];
        if (dx * dx + dy * dy < 4.0 * radius * radius) {
          throw Error("PD blow-up at " + step_text(step_) + ": discs " + std::to_string(m) + " and " +
                      std::to_string(n) + " overlap (centre distance " +
                      std::to_string(std::sqrt(dx * dx + dy * dy) / radius) + " R < 2R)");
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------- checkpoint
void ParticleDynamics::write_checkpoint(h5::File& file, const std::string& group) const {
  file.create_group(group);
  file.set_attribute(group, "method", "pd");
  file.set_attribute(group, "step", static_cast<std::int64_t>(step_));
  file.set_attribute(group, "particles", static_cast<std::int64_t>(particles_.size()));
  file.set_attribute(group, "discs", static_cast<std::int64_t>(discs_ ? discs_->count() : 0));
  file.set_attribute(group, "threads", static_cast<std::int64_t>(thread_count(params_)));
  particles::write_particles(file, group, particles_);
  // Positions at the last list build: the list (and so the summation order) is rebuilt
  // from them on resume, which makes the continuation bit-identical.
  file.write(group + "/list_x", list_.build_x(), "length");
  file.write(group + "/list_y", list_.build_y(), "length");
  particles::write_random(file, group + "/rng_state", random_);
  if (discs_) rigid::write_discs(file, group, *discs_);
}

void ParticleDynamics::read_checkpoint(const h5::File& file, const std::string& group) {
  const std::string where = file.path().string() + ":" + group;
  if (!file.exists(group) || file.attribute_string(group, "method") != "pd") {
    throw Error(where + ": not a PD checkpoint");
  }
  const auto n = static_cast<std::size_t>(file.attribute_int(group, "particles"));
  const auto nd = static_cast<std::size_t>(file.attribute_int(group, "discs"));
  if (n != particles_.size() || nd != (discs_ ? discs_->count() : 0)) {
    throw Error(where + ": checkpoint has " + std::to_string(n) + " particles and " + std::to_string(nd) +
                " discs, the scene builds " + std::to_string(particles_.size()) + " and " +
                std::to_string(discs_ ? discs_->count() : 0) + " (different scene?)");
  }
  auto& p = particles_;
  particles::read_particles(file, group, p);
  particles::read_random(file, group + "/rng_state", random_);
  if (discs_) rigid::read_discs(file, group, *discs_, p);
  step_ = file.attribute_int(group, "step");
  // Rebuild the list exactly as it was built, from the positions of its build.
  std::vector<double> keep_x = p.x, keep_y = p.y;
  p.x = particles::read_doubles_sized(file, group + "/list_x", n);
  p.y = particles::read_doubles_sized(file, group + "/list_y", n);
  rebuild_list(false);
  p.x = std::move(keep_x);
  p.y = std::move(keep_y);
}

// ---------------------------------------------------------------------------- parameters
void ParticleDynamics::write_parameters(h5::File& file, const std::string& object) const {
  const auto& p = params_;
  const auto& d = derived_;
  auto put = [&](const std::string& name, double value, const std::string& units) {
    file.set_attribute(object, name, value);
    file.set_attribute(object, name + "_units", units);
  };
  auto put_int = [&](const std::string& name, std::int64_t value) { file.set_attribute(object, name, value); };
  file.set_attribute(object, "method", "pd");
  file.set_attribute(object, "units",
                     "paper units of the seed paper (Kuzkin et al., section 3): m = 0.09, a = 0.3, f = 0.3 at N0");
  // Scene parameters (as given).
  put_int("fluid_particles", p.fluid_particles);
  put("concentration", p.concentration, "1 (area fraction)");
  put("radius_over_length", p.radius_over_length, "1");
  put("density_ratio", p.density_ratio, "1");
  file.set_attribute(object, "placement", rigid::placement_name(p.placement));
  file.set_attribute(object, "placement_used", rigid::placement_name(rigid::resolve_placement(p.placement, p.concentration)));
  put("reference_particles", p.reference_particles, "1");
  put("reference_mass", p.mass, "mass");
  put("reference_distance", p.distance, "length");
  put("reference_force", p.force, "force");
  put("body_force_ratio", p.body_force, "1 (m g / f at N0, c = 0)");
  put("lattice_ratio", p.lattice_ratio, "1 (a0 / a)");
  put("cutoff_ratio", p.cutoff_ratio, "1 (a_cut / a)");
  put("time_step_ratio", p.time_step, "t*");
  put("random_velocity_ratio", p.random_velocity, "v_s");
  put_int("thermostat", p.thermostat_on ? 1 : 0);
  put("thermostat_strip_width", p.strip_width, "a");
  put("thermostat_time_constant", p.time_constant, "t*");
  put("thermostat_temperature", p.temperature, "f a (thermal kinetic energy per particle)");
  put("initial_viscosity_input", p.initial_viscosity, "mass/time (<= 0: built-in estimate)");
  put_int("initial_flow", p.initial_flow ? 1 : 0);
  put_int("wall_rows", p.wall_rows);
  put("skin", p.skin, "a");
  put("disc_gap", p.disc_gap, "a");
  put("wall_clearance", p.wall_clearance, "a");
  put("fluid_exclusion", p.fluid_exclusion, "a0 (disc displaces the fluid of pi (R_r + this a0)^2)");
  put("ring_offset", p.ring_offset, "a (outer ring at R_r = R + ring_offset)");
  put_int("relaxation_iterations", relaxation_.iterations);
  put("relaxation_initial_force", relaxation_.initial_force, "force (largest on a fluid particle)");
  put("relaxation_final_force", relaxation_.final_force, "force");
  put_int("relaxation_removed", static_cast<std::int64_t>(relaxation_.removed));
  put_int("seed", static_cast<std::int64_t>(p.seed));
  put_int("threads", thread_count(p));
  // Derived at resolution N (eq. 8).
  put_int("lattice_columns", d.columns);
  put("distance", d.distance, "length (a)");
  put("mass", d.mass, "mass (m)");
  put("force", d.force, "force (f)");
  put("lattice_spacing", d.spacing, "length (a0)");
  put("length", d.length, "length (L)");
  put("sound_speed", d.sound_speed, "length/time (v_s)");
  put("time_unit", d.time_unit, "time (t*)");
  put("time_step", d.time_step, "time (dt)");
  put("cutoff", d.cutoff, "length (a_cut)");
  put("fluid_density", d.fluid_density, "mass/length^2 (rho_f)");
  put("suspension_density", density_, "mass/length^2 (rho_s, eq. 5)");
  put("body_force_c0", d.reference_body_force, "length/time^2 (g at c = 0)");
  put("body_force", body_force_, "length/time^2 (g(c) = g0 rho_f / rho_s)");
  put("radius", d.radius, "length (R)");
  put("ring_radius", d.ring_radius, "length (R_r = R + ring_offset a, the outer ring)");
  put_int("discs", discs_ ? static_cast<std::int64_t>(discs_->count()) : 0);
  put_int("fluid_particles_used", static_cast<std::int64_t>(particles_.count(Kind::fluid)));
  put_int("wall_particles", static_cast<std::int64_t>(particles_.count(Kind::wall)));
  put("initial_viscosity", d.initial_viscosity, "mass/time (mu0 of the initial profile)");
  put("temperature", d.temperature, "energy (T0)");
  if (discs_) {
    put("disc_mass", discs_->shape().mass, "mass (m_p)");
    put("disc_inertia", discs_->shape().inertia, "mass*length^2 (Theta_p)");
    put_int("disc_outer_ring", discs_->shape().outer);
    put_int("disc_inner_ring", discs_->shape().inner);
    put_int("disc_members", discs_->shape().members());
  }
}

}  // namespace suspension::pd
