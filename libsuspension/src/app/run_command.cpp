// `suspension run SCENE.yaml [-o RESULT.h5]`, `suspension run --resume RESULT.h5` and
// `suspension report error-vs-time RESULT.h5...` (src/run, README.md there).
// The channel methods register explicitly (simulation.hpp: no static registration), by the
// one campaign::register_methods().
#include <suspension/run/report.hpp>
#include <suspension/run/run.hpp>
#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>

#include <suspension/campaign/campaign.hpp>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"

namespace {

using namespace suspension;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read the scene file " + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct RunArguments {
  std::string scene, output, resume, png;
  int threads = -1;
  bool quiet = false, force = false;
};

void run(const RunArguments& a) {
  campaign::register_methods();
  if (a.scene.empty() == a.resume.empty()) throw Error("give a scene (suspension run SCENE.yaml) or --resume RESULT.h5");
  channel::StopSignals signals;  // SIGINT/SIGTERM: checkpoint and stop between chunks
  channel::RunControl control;
  control.stop_requested = [] { return channel::StopSignals::received(); };
  if (!a.quiet) control.progress = channel::stderr_progress();
  if (a.threads >= 0) control.threads = a.threads;
  if (!a.output.empty()) control.output = a.output;
  control.particles_png = a.png;
  control.force = a.force;
  const auto outcome = [&] {
    try {
      return a.resume.empty() ? channel::run_scene(read_text(a.scene), a.scene, control)
                              : channel::resume_run(a.resume, control);
    } catch (const WriteError& e) {
      // Disk full, quota, permission: say how to go on once there is space.
      const std::string text = e.what();
      const std::string intact = " is intact at its last checkpoint";
      std::string hint = "run the same command again once there is space";
      if (const auto end = text.rfind(intact); end != std::string::npos) {
        const auto begin = text.rfind("; ", end);
        const auto result = text.substr(begin == std::string::npos ? 0 : begin + 2,
                                        end - (begin == std::string::npos ? 0 : begin + 2));
        hint = "continue with 'suspension run --resume " + result + "' once there is space";
      }
      throw WriteError(text + "; " + hint, e.file(), e.error_number());
    }
  }();
  std::fputs(channel::summary(outcome).c_str(), stdout);
  std::fflush(stdout);
  switch (outcome.status) {
    case channel::RunStatus::finished:
      break;
    case channel::RunStatus::stopped:
      // The shell's convention for "ended by signal N" (130 for SIGINT, 143 for SIGTERM).
      app::set_exit_status(128 + (channel::StopSignals::last_signal() ? channel::StopSignals::last_signal() : 15));
      break;
    case channel::RunStatus::failed:
      std::fprintf(stderr, "suspension: error: %s\n", outcome.message.c_str());
      app::set_exit_status(1);
      break;
  }
}

struct ReportArguments {
  std::vector<std::string> results;
  std::string prefix = "error-vs-time";
  double target = 0.01;
};

void report(const ReportArguments& a) {
  std::vector<std::filesystem::path> files(a.results.begin(), a.results.end());
  const auto r = channel::error_vs_time(files, a.target);
  const auto table = channel::format_table(r);
  std::fputs(table.c_str(), stdout);
  write_text_atomically(a.prefix + ".txt", table);
  write_text_atomically(a.prefix + ".csv", channel::format_csv(r));
  channel::plot_report(r, a.prefix + ".png");
  std::printf("\nwrote %s.txt, %s.csv, %s.png\n", a.prefix.c_str(), a.prefix.c_str(), a.prefix.c_str());
}

[[maybe_unused]] const bool registered = app::register_command(20, [](CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run one channel simulation scene (method pd or sph) and write its result file");
  auto args = std::make_shared<RunArguments>();
  auto* scene = cmd->add_option("scene", args->scene, "scene YAML file (keys: src/run/README.md)");
  auto* resume = cmd->add_option("--resume", args->resume, "continue the run stored in RESULT.h5 (its checkpoint)");
  resume->excludes(scene);
  cmd->add_option("-o,--output", args->output, "result file (default: the scene's 'output', else SCENE.h5)")
      ->excludes(resume);
  cmd->add_option("--png", args->png, "picture of the final particles (Fig. 2 left) to this path");
  cmd->add_option("-j,--threads", args->threads,
                  "OpenMP threads, overriding the scene (0: all cores; the series is bit-identical for equal counts)");
  cmd->add_flag("-q,--quiet", args->quiet, "no progress line");
  cmd->add_flag("--force", args->force, "replace an unfinished run at the output path");
  cmd->callback([args] { run(*args); });

  auto* report_cmd = app.add_subcommand("report", "Reports on result files");
  report_cmd->require_subcommand(1);
  auto* evt = report_cmd->add_subcommand(
      "error-vs-time", "Standard error of mu_s against wall seconds after steady state, and against N");
  auto rargs = std::make_shared<ReportArguments>();
  evt->add_option("results", rargs->results, "result files of 'suspension run'")->required();
  evt->add_option("-o,--output", rargs->prefix, "output prefix: PREFIX.txt, PREFIX.csv, PREFIX.png")
      ->capture_default_str();
  evt->add_option("--target", rargs->target, "relative error whose wall time is reported")->capture_default_str();
  evt->callback([rargs] { report(*rargs); });
});

}  // namespace
