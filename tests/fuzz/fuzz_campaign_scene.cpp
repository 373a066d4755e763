// Fuzz target: a campaign scene (YAML text) read by campaign::read_campaign_scene, which
// also reads every run scene the plan makes from it (base and per-method maps).
#include <suspension/campaign/scene.hpp>

#include "method_scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  suspension::fuzz::register_methods_once();
  suspension::fuzz::expect_only_errors([&] {
    (void)suspension::campaign::read_campaign_scene(suspension::fuzz::text_of(data, size), "fuzz-campaign.yaml",
                                                    "/nonexistent-fuzz-directory");
  });
  return 0;
}
