// `mpirun -n 2 campaign_runner SCENE` gives the same table as one process: every run's
// result is fixed by the campaign (seed, N, steps, threads), not by the rank that ran it.
#include <suspension/campaign/campaign.hpp>
#include <suspension/io/atomic_file.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <unistd.h>
#include <fstream>
#include <sstream>

#include "support/temp_dir.hpp"

namespace {

using namespace suspension;
namespace fs = std::filesystem;

const char* scene_text = R"(name: ranks
methods: [pd]
fluid_particles: 400
concentrations: [0, 0.2, 0.3]
realizations: 2
steps: 2000
base: {radius_over_length: 0.15, sample_interval: 10, time_step: 0.005}
fit: {bootstrap_samples: 50}
)";

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CampaignMpi, TwoRanksGiveTheSameTableAsOneProcess) {
  test_support::TempDir one("one"), two("two");
  write_text_atomically(one.path() / "ranks.yaml", scene_text);
  write_text_atomically(two.path() / "ranks.yaml", scene_text);
  campaign::CampaignControl control;
  control.cores = 2;
  control.use_mpi = false;
  const auto single = campaign::run_campaign(campaign::load_campaign_scene(one.path() / "ranks.yaml"), control);
  ASSERT_TRUE(single.complete);

  // Two ranks, one worker each (the runner fills 2 cores shared by the 2 local ranks).
  const std::string command = std::string(MPIEXEC) + " -n 2 --oversubscribe " +
                              (geteuid() == 0 ? "--allow-run-as-root " : "") + CAMPAIGN_RUNNER + " " +
                              (two.path() / "ranks.yaml").string() + " 2 > " + (two.path() / "log.txt").string() +
                              " 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_EQ(status, 0) << read_file(two.path() / "log.txt");
  const std::string log = read_file(two.path() / "log.txt");
  EXPECT_NE(log.find("2 ranks"), std::string::npos) << log;
  EXPECT_EQ(read_file(two.path() / "ranks.csv"), read_file(one.path() / "ranks.csv")) << log;
  EXPECT_NE(log.find("6 of 6 runs finished"), std::string::npos) << log;
  // Rank 1 took runs from the list too (one worker per rank, six runs: both get some).
  const auto at = log.find("rank 1 ran ");
  ASSERT_NE(at, std::string::npos) << log;
  EXPECT_GE(std::atoi(log.c_str() + at + 11), 1) << log;
}

}  // namespace
