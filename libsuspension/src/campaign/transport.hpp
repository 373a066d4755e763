// Messages between the ranks of an MPI campaign (campaign.hpp "Parallelism"). Rank 0
// coordinates: it answers requests for work with run indices, collects "done" reports,
// and writes the campaign file; the other ranks run what they are given. Only the main
// thread of a process calls MPI (MPI_THREAD_FUNNELED); the run workers are other threads.
//
// Protocol (all payloads are arrays of doubles, small enough to be sent eagerly):
//   worker -> 0  request  {free slots}
//   0 -> worker  assign   {run indices}       empty: no more work, end when idle
//   worker -> 0  done     {index, end}        end: 0 finished, 1 stopped, 2 failed
//   worker -> 0  progress {index, fraction, index, fraction, ...}
//   0 -> worker  stop                          checkpoint the runs and end
//   worker -> 0  bye      {}                   the worker has ended
#pragma once

#include <suspension/campaign/campaign.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace suspension::campaign::detail {

enum Tag : int { tag_request = 11, tag_assign = 12, tag_done = 13, tag_progress = 14, tag_stop = 15, tag_bye = 16 };

struct Message {
  int source = 0;
  int tag = 0;
  std::vector<double> data;
};

class Transport {
 public:
  virtual ~Transport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual int local_size() const = 0;  // ranks on this machine (they share its cores)
  virtual bool poll(Message& message) = 0;  // non-blocking receive of any message
  virtual void send(int destination, int tag, const std::vector<double>& data) = 0;
  // Collective: the root's text on every rank.
  virtual std::string broadcast(const std::string& text) = 0;
  // Collective: true when every rank passes the same value.
  virtual bool all_equal(std::uint64_t value) = 0;
  // Ends every rank at once (an error on the coordinator that the others cannot see).
  [[noreturn]] virtual void abort(int code) = 0;
};

// The MPI transport when the process was launched by mpirun with more than one rank and
// the library was built with MPI; null otherwise. Initialises MPI once per process.
std::unique_ptr<Transport> make_mpi_transport();
bool launched_by_mpirun();
bool built_with_mpi();

// A worker rank's whole campaign (worker_rank.cpp): `slots` runs at a time, as rank 0 assigns.
CampaignOutcome run_worker_rank(const CampaignScene& scene, const std::vector<RunSpec>& runs,
                                const CampaignControl& control, Transport& transport, int slots);

}  // namespace suspension::campaign::detail
