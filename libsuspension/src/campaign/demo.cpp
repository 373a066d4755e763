// The embedded demo campaign (campaign.hpp): the first stage of `suspension demo`.
#include <suspension/campaign/campaign.hpp>

namespace suspension::campaign {

std::string demo_campaign_scene() {
  // PD only, small N, four concentrations, two placements each: a real campaign end to
  // end (runs in parallel, mu0 at the same N, mu_r with errors, fits, Fig. 3) in about
  // 2-3 minutes on 2 cores. Its numbers are a demonstration of the pipeline, not a
  // result: at N = 2500 a disc of R = L/20 is only 2.4 a across its radius (about 16
  // particles on its outer ring), and the runs are short (README.md: measured numbers).
  // c <= 0.3 keeps the random placement (c <= 0.4 in the paper) possible with the PD
  // placement gaps of one a at this small R.
  return R"(# suspension demo campaign (embedded; libsuspension/src/campaign/demo.cpp)
# PD, N = 2500, c = 0 ... 0.3, 2 realizations: about 2-3 minutes on 2 cores
name: demo-campaign
methods: [pd]
fluid_particles: 2500
concentrations: [0, 0.1, 0.2, 0.3]
realizations: 2
steps: 50000
threads_per_run: 1
checkpoint_interval: 30
# the demo's runs are far too short for the production's acceptance (steady state
# reliable, window >= 20 tau_int of v_av): every finished run enters its table
min_window_correlation_times: 0
require_steady_state: false
fit:
  bootstrap_samples: 400
)";
}

CampaignOutcome run_demo_campaign(const std::filesystem::path& out_dir, const CampaignControl& control) {
  auto scene = read_campaign_scene(demo_campaign_scene(), "<embedded demo campaign>");
  scene.output_directory = out_dir;
  return run_campaign(scene, control);
}

}  // namespace suspension::campaign
