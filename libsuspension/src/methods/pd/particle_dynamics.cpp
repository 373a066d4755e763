// The PD channel simulation (see particle_dynamics.hpp): construction of the initial
// state (§2), the leap-frog step, measurements, health checks and checkpoints.
#include <suspension/core/error.hpp>
#include <suspension/particles/cell_grid.hpp>
#include <suspension/engine/health.hpp>
#include <suspension/engine/leapfrog.hpp>
#include <suspension/engine/measurements.hpp>
#include <suspension/engine/state_file.hpp>
#include <suspension/particles/channel_lattice.hpp>
#include <suspension/methods/pd/parameter_table.hpp>
#include <suspension/methods/pd/particle_dynamics.hpp>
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

// Pair classes: 0 = eq. (6) (fluid with anything, disc member with wall unless
// `disc_wall: repulsive`), 1 = the repulsive disc-disc law (and disc member with wall under
// `disc_wall: repulsive`); frozen pairs (wall-wall) and same-disc pairs do not interact.
// With `clusters` (pair_kernel: cluster) every pair with a fluid end is the cluster
// kernel's: the list keeps only the pairs of two solid particles, fluid rows are empty.
struct PairClasses {
  const Kind* kind;
  const std::int32_t* body;
  bool wall_repulsive = false;
  bool clusters = false;
  int operator()(std::size_t i, std::size_t j) const {
    if (clusters && (kind[i] == Kind::fluid || kind[j] == Kind::fluid)) return -1;
    if (kind[i] == Kind::wall && kind[j] == Kind::wall) return -1;
    if (kind[i] == Kind::member && kind[j] == Kind::member) return body[i] == body[j] ? -1 : 1;
    if (wall_repulsive && ((kind[i] == Kind::member && kind[j] == Kind::wall) ||
                           (kind[i] == Kind::wall && kind[j] == Kind::member))) {
      return 1;
    }
    return 0;
  }
  // A fluid particle's pairs are all of class 0.
  int row_class(std::size_t i) const {
    if (kind[i] != Kind::fluid) return -1;
    return clusters ? particles::VerletList::empty_row : 0;
  }
};

}  // namespace

ParticleDynamics::ParticleDynamics(const Parameters& params)
    : ChannelMethod(params.seed),
      params_(params),
      derived_(derive(params)),
      fluid_law_(interactions::SplinePair::make(derived_.distance, derived_.force, params.cutoff_ratio)),
      contact_law_(interactions::RepulsivePair::make(derived_.distance, derived_.force)) {
  system_.scale = derived_;
  system_.threads = thread_count(params_);
  build_initial_state();
}

void ParticleDynamics::build_initial_state() {
  const Derived& d = derived_;
  const double a = d.distance;
  const auto lattice = particles::make_channel_lattice(d.columns, d.spacing, params_.wall_rows);
  system_.box = lattice.box;

  // Discs first: the fluid lattice sites they cover are removed. The clearance is
  // measured from the innermost wall row (y = -a0/2, L + a0/2), the placement rule from
  // the planes y = 0 and y = L.
  const auto centres = engine::place_disc_centres(
      system_, {params_.placement, params_.concentration, params_.disc_gap,
                params_.wall_clearance * a - 0.5 * d.spacing});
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
        const double dx = system_.box.minimum_image(lattice.fluid[k].x - c.x), dy = lattice.fluid[k].y - c.y;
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
    if (!removed[k]) system_.particles.add(lattice.fluid[k].x, lattice.fluid[k].y, Kind::fluid, -1, tag++);
  }
  for (const auto& site : lattice.walls) system_.particles.add(site.x, site.y, Kind::wall, -1, tag++);
  engine::add_discs(system_, centres, params_.density_ratio);
  if (params_.thermostat_on) {
    StripThermostat::Params tp;
    tp.width = params_.strip_width * a;
    tp.time_constant = params_.time_constant * d.time_unit;
    tp.temperature = d.temperature;
    tp.mass = d.mass;
    tp.length = d.length;
    thermostat_.emplace(tp);
  }
  system_.list = particles::VerletList(d.cutoff, params_.skin * a, system_.discs ? 2 : 1);
  system_.list.setup(system_.box);  // these two throw if the box is narrower than 3 interaction ranges
  system_.sort_grid.setup(system_.box, system_.list.cutoff() + system_.list.skin());
  rebuild_list(true);
  if (system_.discs) relax_fluid();

  // Eq. (5): rho_s; the body force is renormalised so that rho_s g = rho_f g0 (§2).
  engine::set_density_and_body_force(system_);

  // Initial velocities: Poiseuille profile of the pure fluid plus random velocities of
  // amplitude v0 in a uniformly random direction (fluid only), zero net random momentum.
  const double drive = params_.initial_flow ? d.fluid_density * d.reference_body_force : 0.0;
  const double curvature = drive > 0 ? drive / (2.0 * d.initial_viscosity) : 0.0;  // u = curvature y (L - y)
  auto profile = [&](double yy) { return curvature * yy * (d.length - yy); };
  const double v0 = params_.random_velocity * d.sound_speed;
  std::vector<double> rx, ry;
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < system_.particles.size(); ++i) {
    if (system_.particles.kind[i] != Kind::fluid) continue;
    const double theta = system_.random.uniform(0.0, 2 * std::numbers::pi);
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
  for (std::size_t i = 0; i < system_.particles.size(); ++i) {
    if (system_.particles.kind[i] != Kind::fluid) continue;
    system_.particles.vx[i] = profile(system_.particles.y[i]) + rx[k] - mx;
    system_.particles.vy[i] = ry[k] - my;
    ++k;
  }
  if (system_.discs) {
    for (std::size_t n = 0; n < system_.discs->count(); ++n) {
      system_.discs->vx[n] = profile(system_.discs->y[n]);
      system_.discs->omega[n] = -0.5 * curvature * (d.length - 2.0 * system_.discs->y[n]);  // half the vorticity
    }
    system_.discs->place_members(system_.particles);
  }
  compute_forces();
  if (params_.pair_kernel == Parameters::PairKernel::cluster) {
    // The same initial state as rows4; from here on the fluid's pairs are cluster tiles.
    cluster_mode_ = true;
    // Errors here, not inside a parallel region: a bad SUSPENSION_CLUSTER_ISA, a box too narrow.
    (void)particles::detail::cluster_isa();
    particles::ClusterPairList::check(system_.box, system_.list.cutoff() + system_.list.skin(), 2.0 * derived_.spacing);
    rebuild_list(false);
    compute_forces();
  }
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
  auto& p = system_.particles;
  const double a = derived_.distance;
  const double cap = 0.02 * a, tolerance = 5.0 * derived_.force, closest = 0.75 * a;
  const double skin2 = 0.25 * system_.list.skin() * system_.list.skin();
  relaxation_ = {};
  auto remove_trapped = [&] {
    std::vector<char> trapped(p.size(), 0);
    system_.list.for_each_pair(0, system_.box, p.x, p.y, [&](std::size_t i, std::size_t j, double, double, double r2) {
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
    system_.discs->index_members(p);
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
      const double dx = p.x[i] - system_.list.build_x()[i], dy = p.y[i] - system_.list.build_y()[i];
      moved2 = std::max(moved2, dx * dx + dy * dy);
    }
    if (moved2 > skin2) rebuild_list(true);
  }
  remove_trapped();
}

void ParticleDynamics::ensure_buffers() {
  const int threads = thread_count(params_);
  const std::size_t n = system_.particles.size();
  if (forces_.chunks() != threads || forces_.size() != n) forces_.reset(n, threads);
  xy_.resize(2 * n);
  if (cluster_mode_ && (cluster_forces_.chunks() != threads || cluster_forces_.size() != clusters_.clusters())) {
    cluster_forces_.reset(clusters_.clusters(), threads);
  }
  engine::ensure_buffers(system_);
  if (thermostat_) thermostat_->prepare(threads);
}

void ParticleDynamics::rebuild_list(bool sort) {
  energy_step_ = -1;  // the state changed outside advance(): the fused energy is stale
  ensure_buffers();
  const int threads = thread_count(params_);
#pragma omp parallel num_threads(threads) if (threads > 1)
  rebuild_team(sort);
}

// Called by every thread of the team; ends with a barrier.
void ParticleDynamics::rebuild_team(bool sort) {
  auto& p = system_.particles;
  const int chunks = thread_count(params_);
  if (sort) {
    engine::sort_team(system_);
    particles::for_own_chunks(chunks, [&](int c) {
      const auto [first, last] = particles::chunk_range(p.size(), c, chunks);
      pack_positions(first, last);  // read by the pair loop after the list build's barrier
    });
  }
  const PairClasses classify{p.kind.data(), p.body.data(), params_.disc_wall == Parameters::DiscWall::repulsive,
                             cluster_mode_};
  // After the sort the particles are in the cell order of system_.sort_grid: its bins are reused.
  system_.list.build_team(system_.box, p.x, p.y, classify, chunks, sort ? &system_.sort_grid : nullptr);
  if (cluster_mode_) particles::team_single([&] { build_clusters(); });
  // The strip particles until the next rebuild are among those within skin/2 of it now.
  if (thermostat_) {
    particles::for_own_chunks(chunks, [&](int c) {
      thermostat_->select_candidates_team(p, p.x, system_.box, 0.5 * system_.list.skin(), c);
    });
  }
  engine::count_pairs_team(system_);
}

void ParticleDynamics::pack_positions(std::size_t first, std::size_t last) {
  const auto& p = system_.particles;
  for (std::size_t i = first; i < last; ++i) {
    xy_[2 * i] = p.x[i];
    xy_[2 * i + 1] = p.y[i];
  }
  if (cluster_mode_) {
    for (std::size_t i = first; i < last; ++i) clusters_.pack(i, p.x[i], p.y[i]);
  }
}

// Clusters of the current positions (after the list build, from the same positions) and
// the cluster pairs within the list's range; columns 2 a0 wide (4 particles about a square).
void ParticleDynamics::build_clusters() {
  const auto& p = system_.particles;
  const int threads = thread_count(params_);
  clusters_.build(system_.box, p.x, p.y, p.kind, system_.list.cutoff() + system_.list.skin(), system_.list.skin(),
                  2.0 * derived_.spacing, threads);
  if (cluster_forces_.chunks() != threads || cluster_forces_.size() != clusters_.clusters()) {
    cluster_forces_.reset(clusters_.clusters(), threads);
  }
  cluster_energy_.assign(static_cast<std::size_t>(threads), 0.0);
}

double ParticleDynamics::cluster_energy(const std::vector<double>& per_chunk) const {
  double e = 0.0;
  for (double x : per_chunk) e += x;
  return e;
}

void ParticleDynamics::compute_forces() {
  auto& p = system_.particles;
  energy_step_ = -1;
  ensure_buffers();
  const int threads = thread_count(params_);
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    particles::for_own_chunks(threads, [&](int c) {
      const auto [first, last] = particles::chunk_range(p.size(), c, threads);
      pack_positions(first, last);
    });
    particles::team_barrier();
    if (system_.discs) {
      particles::compute_packed_forces_team(system_.list, system_.box, xy_.data(), forces_, nullptr, fluid_law_,
                                             contact_law_);
    } else {
      particles::compute_packed_forces_team(system_.list, system_.box, xy_.data(), forces_, nullptr, fluid_law_);
    }
    if (cluster_mode_) {
      particles::compute_cluster_forces_team(clusters_, system_.box, cluster_forces_, nullptr, fluid_law_);
    }
    particles::team_barrier();
    particles::for_own_chunks(threads, [&](int c) {
      const auto [first, last] = particles::chunk_range(p.size(), c, threads);
      for (std::size_t i = first; i < last; ++i) {
        particles::touched_force(system_.list, forces_, i, p.fx[i], p.fy[i]);
        if (cluster_mode_) {
          double cx = 0.0, cy = 0.0;
          particles::cluster_force(clusters_, cluster_forces_, i, cx, cy);
          p.fx[i] += cx;
          p.fy[i] += cy;
        }
      }
    });
  }
  if (system_.discs) system_.discs->gather_forces(p);
}

// The PD force model of the leap-frog step (engine/leapfrog.hpp): eq. (6) between fluid,
// wall and member particles, the repulsive disc-disc law, the strip thermostat. Barriers
// (pure fluid): after the displacement check (the rebuild decision and the pair loop need
// all positions), after the pair forces, after the thermostat's partial sums: three per
// step. The drift packs the positions for the pair loop.
// With `energy` set (the last step of advance(), which the driver follows by a sample),
// the pair loop also sums the potential energy (particles::PairEnergySums: the bits of
// the separate pass potential_energy() over the same list and positions).
struct PdForceModel {
  ParticleDynamics& pd;
  particles::PairEnergySums* energy = nullptr;
  static constexpr bool packs_positions = true;
  double* packed() { return pd.xy_.data(); }
  void pack(std::size_t i, double x, double y) {
    if (pd.cluster_mode_) pd.clusters_.pack(i, x, y);
  }
  void rebuild_team(bool sort) { pd.rebuild_team(sort); }
  void forces_team(double) {
    auto& s = pd.system_;
    if (s.discs) {
      particles::compute_packed_forces_team(s.list, s.box, pd.xy_.data(), pd.forces_, energy, pd.fluid_law_,
                                            pd.contact_law_);
    } else {
      particles::compute_packed_forces_team(s.list, s.box, pd.xy_.data(), pd.forces_, energy, pd.fluid_law_);
    }
    if (pd.cluster_mode_) {
      particles::compute_cluster_forces_team(pd.clusters_, s.box, pd.cluster_forces_,
                                             energy ? pd.cluster_energy_.data() : nullptr, pd.fluid_law_);
    }
  }
  void reduce(std::size_t i, double& fx, double& fy) {
    particles::touched_force(pd.system_.list, pd.forces_, i, fx, fy);
    if (pd.cluster_mode_) {  // rows (the solid pairs) + tiles, in that order
      double cx = 0.0, cy = 0.0;
      particles::cluster_force(pd.clusters_, pd.cluster_forces_, i, cx, cy);
      fx += cx;
      fy += cy;
    }
  }
  void after_kick(int c) {
    if (pd.thermostat_) pd.thermostat_->partial_sums(pd.system_.particles, pd.system_.box, c);
  }
  bool barrier_after_kick() const { return pd.thermostat_.has_value(); }
  void end_team(double dt) {
    if (pd.thermostat_) {
      particles::for_own_chunks(pd.system_.threads, [&](int c) { pd.thermostat_->scale(pd.system_.particles, dt, c); });
    }
  }
};

void ParticleDynamics::step_team(bool with_energy) {
  PdForceModel model{*this, with_energy ? &step_energy_ : nullptr};
  engine::leapfrog_step_team(system_, model, system_.body_force);
}

void ParticleDynamics::advance(std::int64_t steps) {
  if (steps <= 0) return;
  ensure_buffers();
  const int threads = thread_count(params_);
  step_energy_.reset(system_.discs ? 2 : 1, threads);
  energy_step_ = -1;
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    // The step's barriers: a short spin, then sleep (particles::TeamBarrier).
#pragma omp single
    barrier_.emplace(omp_get_num_threads());
    const particles::TeamBarrierScope scope(*barrier_);
    // The last step also sums the potential energy: the driver samples after advance().
    for (std::int64_t s = 0; s < steps; ++s) step_team(s + 1 == steps);
  }
  system_.step += steps;
  energy_step_ = system_.step;
}

void ParticleDynamics::refresh() {
  if (system_.discs) system_.discs->place_members(system_.particles);
  rebuild_list(true);
  compute_forces();
}

void ParticleDynamics::keep_fluid_if(const std::function<bool(double, double)>& keep) {
  auto& p = system_.particles;
  std::vector<std::int32_t> order;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid || keep(p.x[i], p.y[i])) order.push_back(static_cast<std::int32_t>(i));
  }
  p.permute(order);  // a selection is a permutation onto fewer elements
  engine::set_density_and_body_force(system_);
  if (system_.discs) system_.discs->index_members(p);
  refresh();
}

double ParticleDynamics::potential_energy() const {
  const auto& p = system_.particles;
  // In the order of the step's energy sum (step_pair_energy), so that both give the same bits.
  double e = particles::step_pair_energy(system_.list, 0, system_.box, p.x, p.y, fluid_law_, thread_count(params_));
  if (system_.discs) {
    e += particles::step_pair_energy(system_.list, 1, system_.box, p.x, p.y, contact_law_, thread_count(params_));
  }
  if (cluster_mode_) {
    // The tiles' energies as the step sums them (the same positions packed the same way,
    // the same kernel; its forces into scratch buffers).
    for (std::size_t i = 0; i < p.size(); ++i) clusters_.pack(i, p.x[i], p.y[i]);
    const int threads = thread_count(params_);
    if (cluster_scratch_.chunks() != threads || cluster_scratch_.size() != clusters_.clusters()) {
      cluster_scratch_.reset(clusters_.clusters(), threads);
    }
    std::vector<double> per_chunk(static_cast<std::size_t>(threads), 0.0);
    particles::compute_cluster_forces_team(clusters_, system_.box, cluster_scratch_, per_chunk.data(), fluid_law_);
    e += cluster_energy(per_chunk);
  }
  return e;
}

double ParticleDynamics::kinetic_energy() const { return engine::kinetic_energy(system_); }

// T with bins of the thermostat's strip width across the channel (README: "Temperature bins").
// The potential energy: summed by the last step's pair loop when the state is still the
// one advance() left (the same bits as potential_energy(): PairEnergySums), else the
// separate pass. A hand edit through mutable_particles() must be followed by refresh(), as
// for the forces (refresh() also drops the step's energy).
channel::Sample ParticleDynamics::sample() const {
  const double u = energy_step_ != system_.step ? potential_energy()
                   : cluster_mode_              ? step_energy_.total() + cluster_energy(cluster_energy_)
                                                : step_energy_.total();
  return engine::measure_sample(system_, u, params_.strip_width * derived_.distance);
}

void ParticleDynamics::add_to_profile(channel::ProfileBins& bins) const { engine::add_to_profile(system_, bins); }

channel::ChannelConstants ParticleDynamics::constants() const { return engine::channel_constants(system_, 0.0); }

channel::Snapshot ParticleDynamics::snapshot() const { return engine::snapshot(system_); }

void ParticleDynamics::check_health() const {
  const std::string at = "PD blow-up at " + step_text(system_.step);
  engine::check_fluid(system_, at, "position or velocity");
  // Runaway energy: 20 times the thermostat's target per particle. The kinetic energy
  // includes the mean flow; when the mean flow alone carries most of it the drive is too
  // strong for PD (a transonic channel, not a heated fluid), and the message says so.
  const auto& p = system_.particles;
  double kinetic = 0.0, mean_vx = 0.0, mobile = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    kinetic += 0.5 * derived_.mass * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
    mean_vx += p.vx[i];
    mobile += 1.0;
  }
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
    throw Error(at + ": kinetic energy per fluid particle " + std::to_string(kinetic / mobile / fa) +
                " fa exceeds the runaway limit " + std::to_string(20.0 * params_.temperature) + " fa" + cause);
  }
  engine::check_discs(system_, at);
}

// ---------------------------------------------------------------------------- checkpoint
void ParticleDynamics::write_checkpoint(h5::File& file, const std::string& group) const {
  engine::write_state(file, group, system_, "pd");
}

void ParticleDynamics::read_checkpoint(const h5::File& file, const std::string& group) {
  energy_step_ = -1;
  engine::read_state(file, group, system_, "pd", "a PD", [&](bool sort) { rebuild_list(sort); });
}

// ---------------------------------------------------------------------------- parameters
void ParticleDynamics::write_parameters(h5::File& file, const std::string& object) const {
  const auto& p = params_;
  const auto& d = derived_;
  const engine::AttributeWriter w{file, object};
  engine::write_channel_parameters(w, "pd", parameter_table(), p, system_);  // the scene keys and the shared rest
  w.put_int("relaxation_iterations", relaxation_.iterations);
  w.put("relaxation_initial_force", relaxation_.initial_force, "force (largest on a fluid particle)");
  w.put("relaxation_final_force", relaxation_.final_force, "force");
  w.put_int("relaxation_removed", static_cast<std::int64_t>(relaxation_.removed));
  w.put("cutoff", d.cutoff, "length (a_cut)");
  w.put("fluid_density", d.fluid_density, "mass/length^2 (rho_f)");
  w.put("body_force", system_.body_force, "length/time^2 (g(c) = g0 rho_f / rho_s)");
  w.put("initial_viscosity", d.initial_viscosity, "mass/time (mu0 of the initial profile)");
  w.put("temperature", d.temperature, "energy (T0)");
}

}  // namespace suspension::pd
