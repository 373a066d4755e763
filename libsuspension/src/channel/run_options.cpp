// The driver's scene keys (run.hpp, README.md "Scene keys of the driver"). Every other
// key belongs to the method's factory; finish() after both rejects the unknown ones.
#include <suspension/channel/run.hpp>
#include <suspension/channel/simulation.hpp>

#include <limits>

namespace suspension::channel {

namespace {
std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text.empty() ? "(no method registered)" : text;
}
}  // namespace

RunOptions read_run_options(yaml::Reader& scene) {
  RunOptions o;
  const auto methods = registered_methods();
  if (!scene.has("method")) scene.fail("method", "(missing)", join(methods), "is required");
  o.method = scene.choice("method", "", methods);
  constexpr auto max_int = std::numeric_limits<std::int64_t>::max();
  o.steps = scene.integer("steps", o.steps, 0, max_int);
  o.seed = static_cast<std::uint64_t>(scene.integer("seed", 1, 0, max_int));
  o.threads = static_cast<int>(scene.integer("threads", o.threads, 0, 4096));
  o.target_error = scene.number("target_error", 0.0, yaml::Range{0.0, 1.0, false, true});
  o.min_steps = scene.integer("min_steps", 0, 0, max_int);
  o.sample_interval = scene.integer("sample_interval", o.sample_interval, 1, 1000000000);
  o.profile_bins = static_cast<int>(scene.integer("profile_bins", o.profile_bins, 3, 100000));
  o.profile_fit_margin = scene.number("profile_fit_margin", o.profile_fit_margin, yaml::closed(0.0, 0.45));
  o.checkpoint_interval = scene.number("checkpoint_interval", o.checkpoint_interval, yaml::positive());
  if (scene.has("snapshots")) {
    auto snapshots = scene.child("snapshots");
    o.snapshot_interval = snapshots.integer("interval", 1000, 1, max_int);
    o.snapshot_file = snapshots.string("file", "");
    snapshots.finish();
  }
  o.output = scene.string("output", "");
  o.plots = scene.boolean("plots", true);
  return o;
}

}  // namespace suspension::channel
