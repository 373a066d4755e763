// mu0 from another campaign (scene key `mu0_from`, issue 12; src/campaign/README.md "mu0 from
// another campaign"). A run's seed is run_seed(seed, c, r), whatever the campaign's name, and a run
// without discs does not see the keys that only place or shape discs: the c = 0 runs of two
// campaigns with the same N, steps, seed and fluid keys are the same runs. A campaign with
// `mu0_from: NAME` plans no c = 0 runs and builds its c = 0 row (mu0, the normalisation of every
// mu_r, mu_s_profile of the definition systematic) from NAME's run files
// OUTPUT/NAME.runs/<method>-c0.000-rK.h5, K = 1 ... realizations, read by read_run_record as its
// own runs are, after checking that each file holds the run this campaign would have made.
#pragma once

#include <suspension/campaign/record.hpp>
#include <suspension/campaign/scene.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace suspension::campaign {

// Keys of a run scene that change nothing in a run without discs (c = 0), so that a borrowed
// run may differ from this campaign's c = 0 run in them (mu0_from.cpp says, key by key, why).
const std::vector<std::string>& disc_only_run_keys();

// The first difference between two run scenes (YAML maps, compared key by key and into nested
// maps; numbers by value), leaving out the top-level keys `ignored`: "" when there is none, else
// "KEY: A against B" (A from `stored`, B from `wanted`; "(absent)" for a missing key).
std::string run_scene_difference(const std::string& stored, const std::string& wanted,
                                 const std::vector<std::string>& ignored);

// The lender's runs folder: OUTPUT/MU0_FROM.runs.
std::filesystem::path lender_runs_directory(const CampaignScene& scene);

// The runs this campaign would make at c = 0 (compose_run; index from `first_index` on), per
// realization and method: their scenes are what a borrowed file must hold. Empty without mu0_from.
std::vector<RunSpec> borrowed_runs(const CampaignScene& scene, std::size_t first_index = 0);

struct BorrowedMu0 {
  std::string campaign;                      // mu0_from ("" = none: no records)
  // One record per borrowed run, borrowed_from = campaign: a finished run read by read_run_record
  // and judged with this campaign's acceptance; any other has status "not finished" and why.
  std::vector<RunRecord> records;
  std::vector<std::filesystem::path> files;  // the borrowed files, in the records' order
  // "" when every borrowed run is finished; else "mu0 from NAME: r2 not finished (why); ..."
  // (the method before rK when the campaign has several).
  std::string note;
  std::string short_note;  // the same without the whys, for the progress line ("... r2, r3 not finished")
};

// The borrowed runs now. Throws suspension::Error naming the borrowed file, the key and both
// values when the file's stored scene (/scene) is not this campaign's c = 0 run (the keys of
// disc_only_run_keys() aside, and checkpoint_interval and plots, which change no result), or when
// it is not a readable result file. A missing or unfinished run is no error: its record says so
// and the table's mu_r is NaN until it is finished (build_table).
BorrowedMu0 read_borrowed_mu0(const CampaignScene& scene, std::size_t first_index = 0);

}  // namespace suspension::campaign
