// The channel of the seed paper (§2): an L x L square, periodic along the flow (x),
// rigid walls across (y, two rows of frozen fluid particles on each side), driven by a
// constant body force g along x. Both methods (PD §2.1, SPH §2.2) simulate it; the
// run driver (src/run) measures mu_s from v_av by eq. (5), checkpoints, resumes and
// writes the result file, and sees a method only through this interface.
//
// Units: the paper's (PD/SPH) units: lengths in the units of a, L; masses of m; time
// of t*; all quantities as the paper states them (m = 0.09, a = 0.3, f = 0.3 at N0 = 4e4).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

// The interface names the HDF5 file of the checkpoints and the YAML reader of the
// factories without including them (io/hdf5.hpp, io/yaml_reader.hpp): the
// physics headers stay free of I/O headers.
namespace suspension::h5 {
class File;
}
namespace suspension::yaml {
class Reader;
}

namespace suspension::channel {

// One instantaneous measurement, taken by the driver every `sample_interval` steps.
struct Sample {
  double time = 0;            // simulation time
  double v_av = 0;            // x-velocity of the centre of mass of all mobile particles
                              // (fluid and proppant), eq. (5)
  double kinetic_energy = 0;  // total, all mobile particles, including rotation of discs
  double potential_energy = 0;
  double temperature = 0;     // thermal kinetic energy per fluid particle (T of §3)
  double momentum_x = 0, momentum_y = 0;  // total linear momentum of mobile particles
};

// Steady profile contribution: the method adds each mobile fluid particle's
// (y, vx, thermal kinetic energy) to the bins of `ProfileBins`.
struct ProfileBins {
  double length = 1;   // L: bins span y in [0, L] (the wall particles are outside)
  int bins = 50;
  std::vector<double> count, sum_vx, sum_vx2, sum_thermal;  // sizes = bins
  void add(double y, double vx, double thermal_kinetic);   // thermal = 0.5 m |v - <v>(y)|^2 approx
  void size_on_first_use();  // default-constructed bins: the four arrays sized to `bins` (add does it too)
};

// What eq. (5) needs, constant over a run: mu_s = rho_s g L^2 / (12 v_av).
struct ChannelConstants {
  double length = 0;        // L
  double body_force = 0;    // g (acceleration along x) applied to every mobile particle
  double density = 0;       // rho_s = (m N_f + m_p N_p) / L^2   eq. (5)
  double fluid_mass = 0;    // m: mass of one fluid particle
  double sound_speed = 0;   // v_s
  double time_unit = 0;     // t* = 2 pi sqrt(m a / 6 f)
  double reference_viscosity = 0;  // SPH: the model's input viscosity; PD: 0 (unknown a priori)
  std::int64_t fluid_particles = 0, discs = 0;
  // The geometry the driver's disc-density measurement needs (run/disc_density.hpp).
  double particle_distance = 0;  // a (the equilibrium distance of eq. 6 at this resolution)
  double disc_radius = 0;        // nominal R (c = pi R^2 N_p / L^2); 0 without discs
  double disc_ring_radius = 0;   // radius of the outer ring of members, R + ring_offset
  // The flow is a fluid between two no-slip walls (PD, SPH): v_av is then the channel's flux
  // mode, whose integrated autocorrelation time cannot fall below rho_s L^2 / (12 mu_s)
  // (src/run/README.md, "The error of v_av"); the driver keeps the run's error from
  // falling below what that floor allows. A test double without this physics leaves it off.
  bool flux_mode_floor = false;
};

// Positions for a picture or an H5MD snapshot.
struct Snapshot {
  std::vector<double> x, y;            // all particles (fluid, wall, disc members)
  std::vector<int> kind;               // 0 fluid, 1 wall, 2 disc member
  // Permanent particle tags (the same particle has the same id in every frame), or empty.
  // A method may reorder its arrays between frames (PD and SPH sort by cell); the H5MD
  // writer stores every frame in ascending id order so that index k is one particle's
  // trajectory, as OVITO and MDAnalysis read it.
  std::vector<std::int32_t> id;
  std::vector<double> disc_x, disc_y, disc_angle, disc_radius;  // disc bodies
  double length = 1;
};

class Simulation {
 public:
  virtual ~Simulation() = default;
  virtual std::string method() const = 0;     // "pd", "sph"
  virtual void advance(std::int64_t steps) = 0;  // steps of the integrator (dt fixed)
  virtual std::int64_t step_count() const = 0;
  virtual double time() const = 0;
  virtual double time_step() const = 0;
  virtual Sample sample() const = 0;
  virtual void add_to_profile(ProfileBins& bins) const = 0;
  virtual ChannelConstants constants() const = 0;
  virtual Snapshot snapshot() const = 0;
  // Throws suspension::Error with a clear message (naming the step) if the state is
  // broken: NaN, runaway energy, overlapping discs. Called by the driver after advance.
  virtual void check_health() const = 0;

  // Complete state (positions, velocities, thermostat state, RNG state, step count) so
  // that a resumed run continues bit-for-bit like an uninterrupted one.
  virtual void write_checkpoint(h5::File& file, const std::string& group) const = 0;
  virtual void read_checkpoint(const h5::File& file, const std::string& group) = 0;
  // Every parameter, with units, as attributes of `object` (a group path).
  virtual void write_parameters(h5::File& file, const std::string& object) const = 0;
};

// Options the driver reads from the scene and hands to the method factory.
struct CommonOptions {
  std::uint64_t seed = 1;
  int threads = 1;
};

// A method's keys of one scene, read once at the edge into the method's own parameter
// struct (pd::Parameters, sph::Parameters) and carried typed from there: the campaign's
// plan, its pool and MPI ranks, and the driver pass this, never YAML (issue 13). `value`
// is the struct; only the registration that read it builds from it (register_method
// pairs the two functions, and build_simulation checks the name).
struct MethodParameters {
  std::string method;                  // the registered name ("pd", "sph")
  std::string file;                    // the scene it was read from (errors of the build)
  std::shared_ptr<const void> value;   // the method's parameter struct
};

// A method registers under its scene name ("pd", "sph") two functions: `read` takes its own
// keys from `scene` (the driver has already read the common keys: method, steps, seed,
// threads, target_error, output...) and checks them; `build` makes the initial state from
// what `read` returned, with the run's seed and thread count (a resumed run's threads come
// from its checkpoint, a command line may override them).
using ReadParameters = std::function<MethodParameters(yaml::Reader& scene, const CommonOptions&)>;
using BuildSimulation = std::function<std::unique_ptr<Simulation>(const MethodParameters&, const CommonOptions&)>;
bool register_method(const std::string& name, ReadParameters read, BuildSimulation build);
// The method's keys of `scene` (InputError for an unknown method, naming the key `method`).
MethodParameters read_method_parameters(const std::string& method, yaml::Reader& scene,
                                        const CommonOptions& options);
std::unique_ptr<Simulation> build_simulation(const MethodParameters& parameters, const CommonOptions& options);
// read_method_parameters, then build_simulation: a scene to a simulation in one call.
std::unique_ptr<Simulation> make_simulation(const std::string& method, yaml::Reader& scene,
                                            const CommonOptions& options);
std::vector<std::string> registered_methods();

}  // namespace suspension::channel
