// A test helper: runs one campaign scene in its own process, like `suspension campaign`
// (the kill -9, lock and MPI tests start it as a child or under mpirun).
//   campaign_runner SCENE.yaml [CORES] [OUTPUT_DIR]
#include <suspension/campaign/campaign.hpp>
#include <suspension/run/run.hpp>
#include <suspension/core/error.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>

int main(int argc, char** argv) {
  using namespace suspension;
  if (argc < 2) {
    std::fprintf(stderr, "usage: campaign_runner SCENE.yaml [CORES] [OUTPUT_DIR]\n");
    return 2;
  }
  try {
    channel::StopSignals signals;
    auto scene = campaign::load_campaign_scene(argv[1]);
    if (argc > 3) scene.output_directory = argv[3];
    campaign::CampaignControl control;
    control.cores = argc > 2 ? std::atoi(argv[2]) : 0;
    control.stop_requested = [] { return channel::StopSignals::received(); };
    const auto out = campaign::run_campaign(scene, control);
    if (out.writer) {
      std::fputs(campaign::summary(out).c_str(), stdout);
    } else {
      std::printf("rank %d ran %zu runs\n", out.rank, out.ran_now);
    }
    return out.stopped ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "campaign_runner: error: %s\n", e.what());
    return 1;
  }
}
