// mu0 from another campaign's c = 0 runs (mu0_from.hpp, README "mu0 from another campaign").
#include <suspension/campaign/mu0_from.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <string>

namespace suspension::campaign {
namespace {

bool ignored_key(const std::vector<std::string>& ignored, const std::string& key) {
  return std::find(ignored.begin(), ignored.end(), key) != ignored.end();
}

std::string text_of(const YAML::Node& n) {
  if (!n || n.IsNull()) return "(absent)";
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

// Two scalars are the same value: the same text, or two numbers of the same value ("0.5", "5e-1").
bool same_scalar(const std::string& a, const std::string& b) {
  if (a == b) return true;
  char* end_a = nullptr;
  char* end_b = nullptr;
  const double x = std::strtod(a.c_str(), &end_a);
  const double y = std::strtod(b.c_str(), &end_b);
  return !a.empty() && !b.empty() && *end_a == '\0' && *end_b == '\0' && x == y;
}

// The first difference under `prefix` ("" at the top, where `ignored` applies).
std::string difference(const YAML::Node& a, const YAML::Node& b, const std::string& prefix,
                       const std::vector<std::string>& ignored) {
  const auto absent = [](const YAML::Node& n) { return !n || n.IsNull(); };
  if (absent(a) && absent(b)) return "";
  if (a && b && a.IsMap() && b.IsMap()) {
    std::vector<std::string> keys;
    for (const auto* m : {&a, &b}) {
      for (const auto& item : *m) {
        const auto k = item.first.as<std::string>();
        if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
      }
    }
    for (const auto& k : keys) {
      if (prefix.empty() && ignored_key(ignored, k)) continue;
      const auto d = difference(a[k], b[k], prefix.empty() ? k : prefix + "." + k, ignored);
      if (!d.empty()) return d;
    }
    return "";
  }
  if (a && b && a.IsScalar() && b.IsScalar() && same_scalar(a.Scalar(), b.Scalar())) return "";
  if (a && b && a.IsSequence() && b.IsSequence() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      const auto d = difference(a[i], b[i], prefix + "[" + std::to_string(i) + "]", ignored);
      if (!d.empty()) return d;
    }
    return "";
  }
  return prefix + ": " + text_of(a) + " against " + text_of(b);
}

}  // namespace

const std::vector<std::string>& disc_only_run_keys() {
  // A run at c = 0 has no discs: ChannelScale::discs = round(c L^2 / (pi R^2)) = 0, so
  // engine::place_disc_centres returns no centres (and draws no random number: the random stream
  // of the fluid is the same), no fluid site is removed, engine::add_discs adds nothing and
  // check_disc_keys checks nothing. Each key below is read only on those paths (PD
  // particle_dynamics.cpp, SPH sph_simulation.cpp, engine/channel_system.cpp, channel_scale.cpp):
  //   placement, disc_gap, wall_clearance   the placement rule (place_disc_centres)
  //   radius_over_length, ring_offset       R and R_r: the disc count (0 at c = 0), the disc shape,
  //                                         the fluid removal and the disc-density measurement
  //   density_ratio                         the disc members' mass (add_discs)
  //   disc_wall                             PD: the law between disc members and wall particles
  //   fluid_exclusion                       the fluid sites a disc displaces (PD: only with centres;
  //                                         SPH: free_lattice_sites keeps every site without centres)
  //   fixed_discs                           SPH: holds system_.discs (none at c = 0)
  // Not here, and so compared: every other key, among them SPH's fill_voids (it builds the fluid
  // lattice by another routine even without discs) and disc_fluid.cutoff (it enters the Verlet
  // list's cutoff), and the fluid's own (body_force, sample_interval, time_step, thermostat, ...).
  static const std::vector<std::string> keys = {"placement",     "disc_gap",    "wall_clearance",
                                                "radius_over_length", "ring_offset", "density_ratio",
                                                "disc_wall",     "fluid_exclusion", "fixed_discs"};
  return keys;
}

std::string run_scene_difference(const std::string& stored, const std::string& wanted,
                                 const std::vector<std::string>& ignored) {
  YAML::Node a, b;
  try {
    a = YAML::Load(stored);
    b = YAML::Load(wanted);
  } catch (const YAML::Exception& e) {
    return std::string("(the scene text does not parse: ") + e.what() + ")";
  }
  return difference(a, b, "", ignored);
}

std::filesystem::path lender_runs_directory(const CampaignScene& scene) {
  return scene.output_directory / (scene.mu0_from + ".runs");
}

std::vector<RunSpec> borrowed_runs(const CampaignScene& scene, std::size_t first_index) {
  std::vector<RunSpec> runs;
  if (scene.mu0_from.empty()) return runs;
  for (int r = 1; r <= scene.realizations; ++r) {
    for (const auto& method : scene.methods) runs.push_back(compose_run(scene, method, 0.0, r, first_index + runs.size()));
  }
  return runs;
}

BorrowedMu0 read_borrowed_mu0(const CampaignScene& scene, std::size_t first_index) {
  BorrowedMu0 out;
  out.campaign = scene.mu0_from;
  if (scene.mu0_from.empty()) return out;
  // Besides the disc-only keys, those that change no result (as for a campaign's own run files).
  auto ignored = disc_only_run_keys();
  ignored.push_back("checkpoint_interval");
  ignored.push_back("plots");
  const auto dir = lender_runs_directory(scene);
  // How many realizations the lender plans (its NAME.h5, when there is one): a run it never
  // makes is never finished, and the note says so.
  std::int64_t lender_realizations = 0;  // 0: not known
  try {
    const auto lender = scene.output_directory / (scene.mu0_from + ".h5");
    if (std::filesystem::exists(lender)) {
      lender_realizations = h5::File::open_read(lender).attribute_int("/campaign", "realizations");
    }
  } catch (const Error&) {
    // a lender file without the attribute (or being replaced): no hint
  }
  std::string missing, short_list;
  for (const auto& spec : borrowed_runs(scene, first_index)) {
    const auto path = dir / spec.file;
    out.files.push_back(path);
    RunRecord record = record_of(spec);
    record.borrowed_from = scene.mu0_from;
    std::string why;
    if (!std::filesystem::exists(path)) {
      why = "no file " + path.string();
      if (lender_realizations > 0 && spec.realization > lender_realizations) {
        why += "; campaign " + scene.mu0_from + " plans only " + std::to_string(lender_realizations) +
               (lender_realizations == 1 ? " realization" : " realizations");
      }
    } else {
      std::string status, stored;
      try {
        const auto f = h5::File::open_read(path);
        status = f.read_string("/status");
        stored = f.read_string("/scene");
      } catch (const Error& e) {
        throw Error("mu0_from: " + scene.mu0_from + ": " + path.string() + " is not a readable run result file (" +
                    e.what() + ")");
      }
      const auto d = run_scene_difference(stored, spec.scene.text, ignored);
      if (!d.empty()) {
        throw Error("mu0_from: " + scene.mu0_from + " (" + scene.file + "): " + path.string() +
                    " is not the pure-fluid run campaign " + scene.name + " would make at c = 0 (its " + spec.label +
                    "): " + d + " (the borrowed file's value against this campaign's). Only keys without effect in "
                    "a run without discs may differ (campaign::disc_only_run_keys()); run c = 0 in this campaign "
                    "instead (drop mu0_from)");
      }
      if (status == "finished") {
        record = read_run_record(path, spec);
        record.borrowed_from = scene.mu0_from;
        // Continued by the lender beyond this campaign's last step: not the run it would make.
        const std::int64_t cap = spec.max_steps > 0 ? spec.max_steps : scene.steps_of(spec.method);
        if (record.steps > cap) {
          throw Error("mu0_from: " + scene.mu0_from + " (" + scene.file + "): " + path.string() + " ran to step " +
                      std::to_string(record.steps) + ", beyond the last step campaign " + scene.name +
                      " would run it to (max_steps " + std::to_string(spec.max_steps) + ", steps " +
                      std::to_string(scene.steps_of(spec.method)) +
                      "): the lender continues its runs further (another max_steps or acceptance); run c = 0 "
                      "in this campaign instead (drop mu0_from), or give it the lender's max_steps");
        }
        // As for an own run (scan_runs): a finished run this campaign would continue is not done.
        const auto next = continuation_steps(record, spec);
        if (next > 0) {
          why = "at step " + std::to_string(record.steps) + ", not accepted here (" + record.rejection +
                "): this campaign would continue it to step " + std::to_string(next);
          record = record_of(spec);
          record.borrowed_from = scene.mu0_from;
        }
      } else {
        why = "status " + status;
      }
    }
    if (!why.empty()) {
      record.status = "not finished";
      record.message = why;
      const std::string run = (scene.methods.size() > 1 ? spec.method + " " : "") + "r" + std::to_string(spec.realization);
      missing += std::string(missing.empty() ? "" : "; ") + run + " not finished (" + why + ")";
      short_list += std::string(short_list.empty() ? "" : ", ") + run;
    }
    out.records.push_back(std::move(record));
  }
  if (!missing.empty()) {
    out.note = "mu0 from " + scene.mu0_from + ": " + missing;
    out.short_note = "mu0 from " + scene.mu0_from + ": " + short_list + " not finished";
  }
  return out;
}

}  // namespace suspension::campaign
