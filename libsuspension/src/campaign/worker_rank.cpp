// A worker rank of an MPI campaign (transport.hpp): asks rank 0 for runs, runs them in a local
// pool, reports progress and ends; rank 0 (campaign.cpp) holds the lock and writes everything.
#include <suspension/campaign/campaign.hpp>

#include <atomic>
#include <chrono>
#include <thread>

#include "pool.hpp"
#include "transport.hpp"

namespace suspension::campaign::detail {

CampaignOutcome run_worker_rank(const CampaignScene& scene, const std::vector<RunSpec>& runs,
                                const CampaignControl& control, Transport& transport, int slots) {
  std::atomic<bool> stop{false};
  bool stopping = false, no_more = false, outstanding = false;
  std::size_t ran = 0;
  using Clock = std::chrono::steady_clock;
  auto last_progress = Clock::now();
  {
    LocalPool pool(runs, runs_directory(scene), slots, [&stop] { return stop.load(); });
    while (true) {
      if (!stopping && control.stop_requested && control.stop_requested()) {
        stopping = true;
        stop = true;
      }
      for (const auto& e : pool.reap()) {
        if (e.end == RunEnd::finished) ++ran;
        transport.send(0, tag_done, {static_cast<double>(e.index), static_cast<double>(static_cast<int>(e.end))});
      }
      if (!stopping && !no_more && !outstanding && pool.free_slots() > 0) {
        transport.send(0, tag_request, {static_cast<double>(pool.free_slots())});
        outstanding = true;
      }
      Message m;
      while (transport.poll(m)) {
        if (m.tag == tag_assign) {
          outstanding = false;
          if (m.data.empty()) no_more = true;
          for (double d : m.data) {
            const auto i = static_cast<std::size_t>(d);
            if (stopping) {
              transport.send(0, tag_done, {d, static_cast<double>(static_cast<int>(RunEnd::stopped))});
            } else {
              pool.start(i);
            }
          }
        } else if (m.tag == tag_stop) {
          stopping = true;
          stop = true;
        }
      }
      if (std::chrono::duration<double>(Clock::now() - last_progress).count() > 2.0) {
        last_progress = Clock::now();
        std::vector<double> p;
        for (const auto& r : pool.running()) {
          p.push_back(static_cast<double>(r.index));
          p.push_back(r.fraction);
        }
        if (!p.empty()) transport.send(0, tag_progress, p);
      }
      if ((no_more || stopping) && pool.idle() && !outstanding) {
        transport.send(0, tag_bye, {});
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  CampaignOutcome out;
  out.writer = false;
  out.rank = transport.rank();
  out.stopped = stopping;
  out.ran_now = ran;
  out.runs = runs.size();
  out.ranks = transport.size();
  out.workers = slots;
  out.threads_per_run = scene.threads_per_run;
  return out;
}

}  // namespace suspension::campaign::detail
