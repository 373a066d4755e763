// Running a campaign (campaign.hpp): the coordinator (rank 0, or the only process), the
// worker ranks of an MPI campaign, the products at the end, and the progress line.
#include <suspension/campaign/campaign.hpp>
#include <suspension/campaign/lock.hpp>
#include <suspension/campaign/mu0_from.hpp>
#include <suspension/campaign/record.hpp>
#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/io/plot.hpp>

#if defined(SUSPENSION_CAMPAIGN_HAVE_PD)
#include <suspension/methods/pd/register.hpp>
#endif
#if defined(SUSPENSION_CAMPAIGN_HAVE_SPH)
#include <suspension/methods/sph/register.hpp>
#endif

#include <hdf5.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "pool.hpp"
#include "transport.hpp"

namespace suspension::campaign {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// FNV-1a over the plan: every rank must expand the same scene into the same runs.
std::uint64_t plan_hash(const std::vector<RunSpec>& runs) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](const std::string& s) {
    for (unsigned char ch : s) {
      h ^= ch;
      h *= 1099511628211ull;
    }
    h ^= 0xff;
    h *= 1099511628211ull;
  };
  for (const auto& r : runs) {
    mix(r.file);
    mix(r.scene.text);
  }
  return h;
}

// Two run scenes are the same run when they differ at most in keys that do not change
// the result (how often it checkpoints, whether it draws PNGs).
bool same_run(const std::string& a, const std::string& b) {
  if (a == b) return true;
  try {
    YAML::Node x = YAML::Load(a), y = YAML::Load(b);
    for (const char* key : {"checkpoint_interval", "plots"}) {
      x.remove(key);
      y.remove(key);
    }
    YAML::Emitter ex, ey;
    ex << x;
    ey << y;
    return std::string(ex.c_str()) == std::string(ey.c_str());
  } catch (const YAML::Exception&) {
    return false;
  }
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

enum class State { pending, running, finished, failed };

int cores_to_fill(const CampaignControl& control) {
  return control.cores > 0 ? control.cores : hardware_cores();
}

// The workers of one process write their run files at the same time: that needs an HDF5
// built thread-safe (Debian's is). Without it, one worker per process (use mpirun -n K to
// fill the machine with processes instead).
bool hdf5_thread_safe() {
  hbool_t safe = 0;
  return H5is_library_threadsafe(&safe) >= 0 && safe;
}

// The state of every run from the files in the runs folder.
struct Scan {
  std::vector<State> states;
  std::vector<std::optional<RunRecord>> records;
};

RunRecord failed_record(const RunSpec& spec, const std::string& message) {
  RunRecord r = record_of(spec);
  r.status = "failed";
  r.message = message;
  return r;
}

std::string failure_message(const std::filesystem::path& result) {
  const auto marker = detail::failure_marker(result);
  if (std::filesystem::exists(marker)) return read_text(marker);
  try {
    const auto f = h5::File::open_read(result);
    return f.attribute_string("/status", "message");
  } catch (const Error&) {
    return "the run failed (no message recorded)";
  }
}

Scan scan_runs(const CampaignScene& scene, const std::vector<RunSpec>& runs, bool retry_failed) {
  Scan s;
  s.states.assign(runs.size(), State::pending);
  s.records.resize(runs.size());
  const auto dir = runs_directory(scene);
  for (const auto& spec : runs) {
    const auto path = dir / spec.file;
    const auto marker = detail::failure_marker(path);
    if (std::filesystem::exists(path)) {
      std::string status, stored;
      try {
        const auto f = h5::File::open_read(path);
        status = f.read_string("/status");
        stored = f.read_string("/scene");
      } catch (const Error& e) {
        throw Error(path.string() + " is not a readable run result file (" + e.what() +
                    "); move it away and start the campaign again to redo that run");
      }
      if (!same_run(stored, spec.scene.text)) {
        throw Error(path.string() + " holds a run of a different scene than campaign " + scene.name + " (" +
                    scene.file + ") now gives run '" + spec.label +
                    "' (a changed N, steps, base or threads_per_run?). Give the changed campaign another name, or "
                    "move " + dir.string() + " away to start it over");
      }
      if (status == "finished") {
        auto record = read_run_record(path, spec);
        // A finished run whose window is short is continued (pending) up to max_steps.
        if (continuation_steps(record, spec.max_steps, spec.min_window) == 0) {
          s.states[spec.index] = State::finished;
          s.records[spec.index] = std::move(record);
        }
      } else if (status == "failed" && !retry_failed) {
        s.states[spec.index] = State::failed;
        s.records[spec.index] = failed_record(spec, failure_message(path));
      }
      // running / stopped: pending, resumed from its checkpoint
    } else if (std::filesystem::exists(marker) && !retry_failed) {
      s.states[spec.index] = State::failed;
      s.records[spec.index] = failed_record(spec, read_text(marker));
    }
  }
  return s;
}

std::vector<RunRecord> ended_records(const std::vector<std::optional<RunRecord>>& records) {
  std::vector<RunRecord> out;
  for (const auto& r : records) {
    if (r) out.push_back(*r);
  }
  return out;
}

// The records of the table: the campaign's own ended runs, then the borrowed c = 0 runs
// (mu0_from.hpp; their indices follow the plan's).
std::vector<RunRecord> with_borrowed(std::vector<RunRecord> own, const BorrowedMu0& borrowed) {
  own.insert(own.end(), borrowed.records.begin(), borrowed.records.end());
  return own;
}

std::string concentration_text(double c) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", c);
  return b;
}

// ---- the coordinator ----------------------------------------------------------------

class Coordinator {
 public:
  Coordinator(const CampaignScene& scene, const std::vector<RunSpec>& runs, const CampaignControl& control,
              detail::Transport* transport)
      : scene_(scene), runs_(runs), control_(control), transport_(transport), dir_(runs_directory(scene)) {}

  // Lock, create the folders, scan the run files.
  void prepare() {
    std::filesystem::create_directories(dir_);
    lock_.emplace(scene_.output_directory / (scene_.name + ".lock"));
    auto s = scan_runs(scene_, runs_, control_.retry_failed);
    states_ = std::move(s.states);
    records_ = std::move(s.records);
    // mu0_from: a borrowed file that is not this campaign's c = 0 run refuses the campaign here,
    // before anything runs.
    borrowed_ = read_borrowed_mu0(scene_, runs_.size());
  }

  CampaignOutcome run(int slots);

 private:
  void on_end(std::size_t index, detail::RunEnd end, const std::string& message);
  void stop_writing(const std::string& message);  // a write failed: stop the campaign
  void write_intermediate();
  void report_progress(const detail::LocalPool& pool, bool force);
  void handle(const detail::Message& m, std::deque<std::size_t>& queue);

  const CampaignScene& scene_;
  const std::vector<RunSpec>& runs_;
  const CampaignControl& control_;
  detail::Transport* transport_;
  std::filesystem::path dir_;
  std::optional<CampaignLock> lock_;
  std::vector<State> states_;
  std::vector<std::optional<RunRecord>> records_;
  BorrowedMu0 borrowed_;  // mu0_from: the lender's c = 0 runs, read again with every table
  std::atomic<bool> stop_{false};
  bool stopping_ = false;
  int remotes_active_ = 0;
  std::map<std::size_t, double> remote_fraction_;
  std::size_t ran_now_ = 0, ended_now_ = 0;
  std::vector<std::string> failures_;
  std::string write_error_;  // the first failed write (disk full ...): the campaign stops
  Clock::time_point start_ = Clock::now(), last_progress_ = Clock::now();
};

void Coordinator::write_intermediate() {
  auto fast = scene_;
  fast.fit.bootstrap_samples = 0;  // the full fits (bootstrap) at the end of the campaign
  try {
    borrowed_ = read_borrowed_mu0(scene_, runs_.size());  // the lender may have finished more
  } catch (const Error& e) {
    // changed under a running campaign: no mu0 now, and said so; the products refuse at the end
    borrowed_ = BorrowedMu0{};
    borrowed_.note = e.what();
  }
  const auto records = with_borrowed(ended_records(records_), borrowed_);
  const auto table = build_table(fast, records, runs_.size());
  write_campaign_file(fast, records, table, false, products_of(scene_).h5);
}

void Coordinator::on_end(std::size_t index, detail::RunEnd end, const std::string& message) {
  const auto& spec = runs_[index];
  const auto path = dir_ / spec.file;
  remote_fraction_.erase(index);
  switch (end) {
    case detail::RunEnd::finished:
      states_[index] = State::finished;
      records_[index] = read_run_record(path, spec);
      ++ran_now_;
      ++ended_now_;
      write_intermediate();
      break;
    case detail::RunEnd::stopped:
      states_[index] = State::pending;
      break;
    case detail::RunEnd::failed: {
      states_[index] = State::failed;
      const std::string why = message.empty() ? failure_message(path) : message;
      records_[index] = failed_record(spec, why);
      failures_.push_back(spec.label + ": " + why);
      ++ended_now_;
      write_intermediate();
      break;
    }
    case detail::RunEnd::write_failed:
      states_[index] = State::pending;  // resumed from its last checkpoint next time
      stop_writing(spec.label + ": " + (message.empty() ? "a file could not be written" : message));
      break;
  }
}

void Coordinator::stop_writing(const std::string& message) {
  if (write_error_.empty()) write_error_ = message;
  stopping_ = true;
  stop_ = true;  // the running runs checkpoint and stop at their next chunk
  for (int r = 1; transport_ && r < transport_->size(); ++r) transport_->send(r, detail::tag_stop, {});
}

void Coordinator::handle(const detail::Message& m, std::deque<std::size_t>& queue) {
  switch (m.tag) {
    case detail::tag_request: {
      const auto wanted = m.data.empty() ? 1 : static_cast<std::size_t>(m.data[0]);
      std::vector<double> given;
      while (!stopping_ && !queue.empty() && given.size() < wanted) {
        const auto i = queue.front();
        queue.pop_front();
        states_[i] = State::running;
        remote_fraction_[i] = 0;
        given.push_back(static_cast<double>(i));
      }
      transport_->send(m.source, detail::tag_assign, given);
      break;
    }
    case detail::tag_done:
      if (m.data.size() >= 2) {
        on_end(static_cast<std::size_t>(m.data[0]), static_cast<detail::RunEnd>(static_cast<int>(m.data[1])), "");
      }
      break;
    case detail::tag_progress:
      for (std::size_t k = 0; k + 1 < m.data.size(); k += 2) {
        remote_fraction_[static_cast<std::size_t>(m.data[k])] = m.data[k + 1];
      }
      break;
    case detail::tag_bye:
      --remotes_active_;
      break;
    default:
      break;
  }
}

void Coordinator::report_progress(const detail::LocalPool& pool, bool force) {
  if (!control_.progress) return;
  if (!force && seconds_since(last_progress_) < 1.0) return;
  last_progress_ = Clock::now();
  CampaignProgress p;
  p.total = runs_.size();
  std::map<std::size_t, double> running = remote_fraction_;
  for (const auto& r : pool.running()) running[r.index] = r.fraction;
  double in_flight = 0;
  std::set<double> current;
  for (const auto& [i, f] : running) {
    in_flight += f;
    char label[160];
    std::snprintf(label, sizeof label, "%s %.0f%%", runs_[i].label.c_str(), 100 * f);
    p.running_labels.push_back(label);
    current.insert(runs_[i].concentration);
  }
  for (auto s : states_) {
    if (s == State::finished) ++p.finished;
    if (s == State::failed) ++p.failed;
  }
  p.running = running.size();
  p.note = borrowed_.short_note.empty() ? borrowed_.note : borrowed_.short_note;
  p.fraction_done = p.total ? (static_cast<double>(p.finished + p.failed) + in_flight) / static_cast<double>(p.total) : 1;
  p.elapsed_seconds = seconds_since(start_);
  const double done_now = static_cast<double>(ended_now_) + in_flight;
  const double remaining = static_cast<double>(p.total - p.finished - p.failed) - in_flight;
  if (done_now > 0.02 && p.elapsed_seconds > 2) p.eta_seconds = remaining * p.elapsed_seconds / done_now;
  for (double c : current) p.current += (p.current.empty() ? "c = " : ", ") + concentration_text(c);
  control_.progress(p);
}

CampaignOutcome Coordinator::run(int slots) {
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    if (states_[i] == State::pending) queue.push_back(i);
  }
  remotes_active_ = transport_ ? transport_->size() - 1 : 0;
  {
    detail::LocalPool pool(runs_, dir_, slots, [this] { return stop_.load(); });
    if (!queue.empty() || remotes_active_ > 0) report_progress(pool, true);
    while (true) {
      if (!stopping_ && control_.stop_requested && control_.stop_requested()) {
        stopping_ = true;
        stop_ = true;
        for (int r = 1; transport_ && r < transport_->size(); ++r) transport_->send(r, detail::tag_stop, {});
      }
      while (!stopping_ && pool.free_slots() > 0 && !queue.empty()) {
        const auto i = queue.front();
        queue.pop_front();
        states_[i] = State::running;
        pool.start(i);
      }
      try {
        for (const auto& e : pool.reap()) on_end(e.index, e.end, e.message);
        if (transport_) {
          detail::Message m;
          while (transport_->poll(m)) handle(m, queue);
        }
      } catch (const WriteError& e) {  // the campaign file could not be written
        stop_writing(e.what());
      }
      report_progress(pool, false);
      if (pool.idle() && (queue.empty() || stopping_) && remotes_active_ == 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    report_progress(pool, true);
  }
  if (!write_error_.empty()) {
    // Disk full (or quota, permission): stop with the one message; every finished run is
    // kept in its file, every unfinished one keeps its last checkpoint.
    std::size_t finished = 0;
    for (auto s : states_) finished += s == State::finished ? 1 : 0;
    throw WriteError("campaign " + scene_.name + " stopped: " + write_error_ + "; " + std::to_string(finished) +
                         " of " + std::to_string(runs_.size()) + " runs are finished and kept in " + dir_.string() +
                         "; run the same command again once there is space",
                     "", 0);
  }

  CampaignOutcome out;
  out.runs = runs_.size();
  out.ranks = transport_ ? transport_->size() : 1;
  out.workers = slots;
  out.threads_per_run = scene_.threads_per_run;
  out.ran_now = ran_now_;
  out.stopped = stopping_;
  out.failures = failures_;
  bool complete = true;
  for (auto s : states_) {
    if (s == State::finished) ++out.finished;
    if (s == State::failed) ++out.failed;
    if (s == State::pending || s == State::running) complete = false;
  }
  out.complete = complete;
  return out;
}

// Write the products from the records of the campaign's own runs and the borrowed c = 0 runs
// (mu0_from, read now); what was made goes to `out.made`.
void write_products(const CampaignScene& scene, const std::vector<RunRecord>& own, std::size_t planned,
                    bool complete, bool all_products, CampaignOutcome& out) {
  const auto borrowed = read_borrowed_mu0(scene, planned);
  out.mu0_note = borrowed.note;
  const auto records = with_borrowed(own, borrowed);
  const auto table = build_table(scene, records, planned);
  const auto p = products_of(scene);
  out.products = p;
  out.cpu_seconds = table.cpu_seconds;
  write_campaign_file(scene, records, table, complete, p.h5);
  out.made.emplace_back("campaign file (runs, table, fits, provenance)", p.h5);
  out.report = table_report(scene, table);
  if (!all_products) return;
  write_text_atomically(p.csv, table_csv(scene, table));
  out.made.emplace_back("table mu_s(c), mu_r(c) (CSV)", p.csv);
  write_text_atomically(p.fits, out.report);
  out.made.emplace_back("table and fits (text)", p.fits);
  if (table.best_set() && best_valid_fit(*table.best_set())) {
    write_closure_file(scene, table, p.closure);
    out.made.emplace_back("best-ranked closure (" + best_valid_fit(*table.best_set())->model() + ")", p.closure);
  }
  const bool can_plot = plot::available();
  if (can_plot) {
    plot_figure3(scene, table, p.png);
    out.made.emplace_back("Fig. 3: mu_s/mu0 against c with the fitted closures", p.png);
  }
  // The same rule for the sub-campaigns: no borrowed c = 0 run while one of them is missing.
  std::vector<RunRecord> cost_records = records;
  if (!borrowed.note.empty()) {
    std::erase_if(cost_records, [](const RunRecord& r) { return !r.borrowed_from.empty(); });
  }
  const auto cost = error_vs_cost(scene, cost_records, runs_directory(scene));
  write_text_atomically(p.error_vs_cost_csv, error_vs_cost_csv(cost));
  out.made.emplace_back("stderr of c*_MP against CPU-hours (CSV)", p.error_vs_cost_csv);
  if (can_plot && cost.fit_valid) {
    plot_error_vs_cost(cost, scene.name + ": uncertainty of c*_{MP} against compute", p.error_vs_cost_png);
    out.made.emplace_back("stderr of c*_MP against CPU-hours (PNG)", p.error_vs_cost_png);
  }
}

std::string duration_text(double seconds) {
  if (!(seconds >= 0)) return "?";
  char b[64];
  const auto s = static_cast<long long>(seconds + 0.5);
  if (s >= 86400) {
    std::snprintf(b, sizeof b, "%lldd%02lldh", s / 86400, (s % 86400) / 3600);
  } else if (s >= 3600) {
    std::snprintf(b, sizeof b, "%lldh%02lldm", s / 3600, (s % 3600) / 60);
  } else if (s >= 60) {
    std::snprintf(b, sizeof b, "%lldm%02llds", s / 60, s % 60);
  } else {
    std::snprintf(b, sizeof b, "%llds", s);
  }
  return b;
}

}  // namespace

void register_methods() {
  static std::once_flag once;
  std::call_once(once, [] {
#if defined(SUSPENSION_CAMPAIGN_HAVE_PD)
    pd::register_method();
#endif
#if defined(SUSPENSION_CAMPAIGN_HAVE_SPH)
    sph::register_method();
#endif
  });
}

int hardware_cores() {
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? static_cast<int>(n) : 1;
}

bool mpi_available() { return detail::built_with_mpi(); }

CampaignOutcome run_campaign(const CampaignScene& scene, const CampaignControl& control) {
  register_methods();
  const auto runs = plan_runs(scene);
  std::unique_ptr<detail::Transport> transport = control.use_mpi ? detail::make_mpi_transport() : nullptr;
  const int ranks_here = transport ? std::max(1, transport->local_size()) : 1;
  const int cores = std::max(1, cores_to_fill(control) / ranks_here);
  const int slots = hdf5_thread_safe() ? std::max(1, cores / scene.threads_per_run) : 1;

  if (!transport) {
    Coordinator coordinator(scene, runs, control, nullptr);
    coordinator.prepare();
    auto out = coordinator.run(slots);
    write_products(scene, [&] {
      auto s = scan_runs(scene, runs, false);
      return ended_records(s.records);
    }(), runs.size(), out.complete, out.complete && control.products, out);
    return out;
  }

  // MPI: every rank must have the same plan; rank 0 locks and scans, and says if it could.
  std::string problem;
  if (!transport->all_equal(plan_hash(runs))) {
    problem = "the MPI ranks read different campaign scenes (" + scene.file +
              "): every rank must see the same file";
  }
  std::optional<Coordinator> coordinator;
  if (problem.empty() && transport->rank() == 0) {
    try {
      coordinator.emplace(scene, runs, control, transport.get());
      coordinator->prepare();
    } catch (const std::exception& e) {
      problem = e.what();
    }
  }
  problem = transport->broadcast(transport->rank() == 0 ? problem : std::string());
  if (!problem.empty()) throw Error(problem);
  if (transport->rank() != 0) return detail::run_worker_rank(scene, runs, control, *transport, slots);
  try {
    auto out = coordinator->run(slots);
    write_products(scene, [&] {
      auto s = scan_runs(scene, runs, false);
      return ended_records(s.records);
    }(), runs.size(), out.complete, out.complete && control.products, out);
    return out;
  } catch (const std::exception& e) {
    // The other ranks cannot learn of it through the protocol: end them all.
    std::fprintf(stderr, "suspension: error: campaign coordinator (rank 0): %s\n", e.what());
    std::fflush(stderr);
    transport->abort(1);
    throw;  // not reached: abort ends the process
  }
}

CampaignOutcome rebuild_products(const CampaignScene& scene) {
  const auto runs = plan_runs(scene);
  CampaignLock lock(scene.output_directory / (scene.name + ".lock"));
  const auto s = scan_runs(scene, runs, false);
  CampaignOutcome out;
  out.runs = runs.size();
  bool complete = true;
  for (auto st : s.states) {
    if (st == State::finished) ++out.finished;
    if (st == State::failed) ++out.failed;
    if (st == State::pending) complete = false;
  }
  out.complete = complete;
  write_products(scene, ended_records(s.records), runs.size(), complete, true, out);
  return out;
}

std::function<void(const CampaignProgress&)> stderr_campaign_progress(const std::string& name) {
  const bool terminal = isatty(STDERR_FILENO) != 0;
  auto last = std::make_shared<Clock::time_point>(Clock::now() - std::chrono::hours(1));
  return [terminal, last, name](const CampaignProgress& p) {
    const bool end = p.running == 0 && p.finished + p.failed == p.total;
    if (!terminal && !end && seconds_since(*last) < 10.0) return;
    *last = Clock::now();
    const int width = 24;
    const int filled = static_cast<int>(std::lround(std::clamp(p.fraction_done, 0.0, 1.0) * width));
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar += std::string(static_cast<std::size_t>(width - filled), '.');
    std::string running;
    for (std::size_t i = 0; i < p.running_labels.size() && i < 4; ++i) {
      running += (i ? ", " : "") + p.running_labels[i];
    }
    if (p.running_labels.size() > 4) running += ", ...";
    char line[1024];
    std::snprintf(line, sizeof line, "campaign %s [%s] %zu/%zu runs done%s, %zu running%s%s | ETA %s%s%s | %s",
                  name.c_str(), bar.c_str(), p.finished + p.failed, p.total,
                  p.failed ? (" (" + std::to_string(p.failed) + " failed)").c_str() : "", p.running,
                  p.current.empty() ? "" : " at ", p.current.c_str(), duration_text(p.eta_seconds).c_str(),
                  p.note.empty() ? "" : " | ", p.note.c_str(), running.c_str());
    if (terminal) {
      std::fprintf(stderr, "\r%-160.160s", line);
      if (end) std::fputc('\n', stderr);
    } else {
      std::fprintf(stderr, "%s\n", line);
    }
    std::fflush(stderr);
  };
}

std::string summary(const CampaignOutcome& o) {
  std::ostringstream out;
  out << "campaign: " << o.finished << " of " << o.runs << " runs finished";
  if (o.failed) out << ", " << o.failed << " failed";
  out << " (" << o.ran_now << " in this session; " << o.ranks << " rank" << (o.ranks > 1 ? "s" : "") << " x "
      << o.workers << " worker" << (o.workers > 1 ? "s" : "") << " x " << o.threads_per_run << " thread"
      << (o.threads_per_run > 1 ? "s" : "") << " per run)";
  if (o.writer) {
    char cpu[64];
    std::snprintf(cpu, sizeof cpu, "%.3g", o.cpu_seconds / 3600.0);
    out << "; compute " << cpu << " CPU-hours";
  }
  out << "\n";
  if (!o.mu0_note.empty()) out << o.mu0_note << " (mu_r is NaN until it is)\n";
  if (o.stopped) out << "stopped on request: every unfinished run keeps its checkpoint; run the campaign again to continue\n";
  if (!o.complete && !o.stopped && o.writer) out << "incomplete: run the campaign again to continue\n";
  for (const auto& f : o.failures) out << "failed: " << f << "\n";
  for (const auto& [what, path] : o.made) out << "  " << path.string() << "  " << what << "\n";
  return out.str();
}

}  // namespace suspension::campaign
