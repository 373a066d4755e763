// `suspension campaign SCENE.yaml`: run or continue a campaign (src/campaign, README.md
// there) and write its products; `mpirun -n K suspension campaign SCENE.yaml` spreads it
// over K ranks. A scene with `cases:` is a list of extreme cases (extremes.hpp).
#include <suspension/campaign/campaign.hpp>
#include <suspension/campaign/extremes.hpp>
#include <suspension/run/run.hpp>
#include <suspension/core/error.hpp>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "command.hpp"

namespace {

using namespace suspension;

struct CampaignArguments {
  std::string scene, output_dir;
  int cores = 0;
  bool retry_failed = false, products_only = false, quiet = false;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "<file>", path, "an existing, readable campaign scene", "cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void run(const CampaignArguments& a) {
  const std::filesystem::path path(a.scene);
  const std::string text = read_text(a.scene);
  channel::StopSignals signals;  // SIGINT/SIGTERM: every run checkpoints, the campaign ends "stopped"
  campaign::CampaignControl control;
  control.cores = a.cores;
  control.retry_failed = a.retry_failed;
  control.stop_requested = [] { return channel::StopSignals::received(); };

  if (campaign::is_extreme_scene(text)) {
    auto scene = campaign::read_extreme_scene(text, a.scene, path.parent_path());
    if (!a.output_dir.empty()) scene.common.output_directory = a.output_dir;
    if (!a.quiet) control.progress = campaign::stderr_campaign_progress(scene.common.name);
    const auto out = campaign::run_extremes(scene, control);
    std::fputs(out.text.c_str(), stdout);
    std::printf("\nwrote %s and %s\n", out.report.string().c_str(), out.csv.string().c_str());
    if (out.stopped) app::set_exit_status(128 + (channel::StopSignals::last_signal() ? channel::StopSignals::last_signal() : 15));
    return;
  }

  auto scene = campaign::read_campaign_scene(text, a.scene, path.parent_path());
  if (!a.output_dir.empty()) scene.output_directory = a.output_dir;
  if (a.products_only) {
    const auto out = campaign::rebuild_products(scene);
    std::fputs(out.report.c_str(), stdout);
    std::fputs(("\n" + campaign::summary(out)).c_str(), stdout);
    return;
  }
  if (!a.quiet) control.progress = campaign::stderr_campaign_progress(scene.name);
  const auto out = campaign::run_campaign(scene, control);
  if (!out.writer) return;  // an MPI worker rank: rank 0 reports
  std::fputs(out.report.c_str(), stdout);
  std::fputs(("\n" + campaign::summary(out)).c_str(), stdout);
  std::fflush(stdout);
  if (out.stopped) {
    app::set_exit_status(128 + (channel::StopSignals::last_signal() ? channel::StopSignals::last_signal() : 15));
  } else if (out.failed > 0) {
    app::set_exit_status(3);  // finished, but some runs failed (listed above)
  }
}

[[maybe_unused]] const bool registered = suspension::app::register_command(30, [](CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "campaign",
      "Run or continue a campaign: ensembles over concentration, the mu_s/mu0 table, the fitted closures, Fig. 3 "
      "(under mpirun: spread over the ranks)");
  auto args = std::make_shared<CampaignArguments>();
  cmd->add_option("scene", args->scene, "campaign scene YAML (keys: libsuspension/src/campaign/README.md)")
      ->required();
  cmd->add_option("-j,--cores", args->cores,
                  "cores of this machine to fill (default: all); workers = cores / threads_per_run");
  cmd->add_option("-o,--output-dir", args->output_dir, "folder of the products (default: the scene's output_directory)");
  cmd->add_flag("--retry-failed", args->retry_failed, "start the runs that failed before again");
  cmd->add_flag("--products-only", args->products_only,
                "run nothing: rebuild NAME.h5, NAME.csv, the closure and the PNGs from the run files");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress line");
  cmd->callback([args] { run(*args); });
});

}  // namespace
