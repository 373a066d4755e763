// Extreme cases (extremes.hpp): plan, run through the worker pool, judge, report.
#include <suspension/campaign/extremes.hpp>
#include <suspension/campaign/lock.hpp>
#include <suspension/campaign/record.hpp>
#include <suspension/closure.hpp>
#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/io/yaml_reader.hpp>


#include <hdf5.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "pool.hpp"

namespace suspension::campaign {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string g(double v, int precision = 4) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", precision, v);
  return b;
}

// The base map of `common` merged with the case keys, as the base of a one-concentration
// campaign: plan_runs then builds the run scene exactly as for a campaign.
CampaignScene single(const ExtremeScene& scene, const ExtremeCase& c, double concentration, const std::string& tag) {
  CampaignScene s = scene.common;
  s.concentrations = {concentration};
  s.realizations = 1;
  s.fluid_particles = c.fluid_particles;
  s.steps = c.steps;
  s.steps_per_method.clear();
  YAML::Node base = s.base_yaml.empty() ? YAML::Node(YAML::NodeType::Map) : YAML::Load(s.base_yaml);
  if (!c.keys_yaml.empty()) {
    for (const auto& item : YAML::Load(c.keys_yaml)) base[item.first.as<std::string>()] = YAML::Clone(item.second);
  }
  YAML::Emitter out;
  out << base;
  s.base_yaml = base.size() ? out.c_str() : "";
  s.name = tag;
  return s;
}

}  // namespace

bool is_extreme_scene(const std::string& text) {
  try {
    const YAML::Node node = YAML::Load(text);
    return node.IsMap() && node["cases"];
  } catch (const YAML::Exception&) {
    return false;
  }
}

ExtremeScene read_extreme_scene(const std::string& text, const std::string& file,
                                const std::filesystem::path& relative_to) {
  // The common keys are those of a campaign; `cases` is read here and hidden from it.
  YAML::Node node = YAML::Load(text);
  if (!node.IsMap() || !node["cases"]) {
    throw InputError(file, "cases", "<absent>", "a list of cases {name, concentration, keys, what}", "is required");
  }
  const YAML::Node cases = YAML::Clone(node["cases"]);
  node.remove("cases");
  if (node["concentrations"] || node["realizations"] || node["mu0_from"]) {
    throw InputError(file, node["concentrations"] ? "concentrations" : node["realizations"] ? "realizations" : "mu0_from",
                     "<given>",
                     "no such key in a scene of extreme cases (each case gives its concentration and runs its own "
                     "pure-fluid reference)",
                     "does not apply");
  }
  YAML::Emitter rest;
  rest << node;
  ExtremeScene s;
  s.common = read_campaign_scene(rest.c_str(), file, relative_to);
  s.common.text = text;
  if (!cases.IsSequence() || cases.size() == 0) {
    throw InputError(file, "cases", "<not a list>", "a non-empty list of cases", "is not a list");
  }
  for (std::size_t i = 0; i < cases.size(); ++i) {
    yaml::Reader item(cases[i], file, "cases[" + std::to_string(i) + "]");
    if (!item.is_map()) item.fail("", "<not a map>", "a map {name, concentration, keys, what}", "is not a map");
    ExtremeCase c;
    c.name = item.string_required("name");
    if (c.name.empty() || c.name.find_first_of("/\\ \t") != std::string::npos) {
      item.fail("name", c.name, "a file name without '/' or blanks", "cannot name the run file");
    }
    for (const auto& other : s.cases) {
      if (other.name == c.name) item.fail("name", c.name, "a name no other case has", "is used twice");
    }
    c.concentration = item.number_required("concentration", yaml::closed(0.0, 0.7));
    c.what = item.string("what", c.name);
    c.fluid_particles = item.integer("fluid_particles", s.common.fluid_particles, 100, 100000000);
    c.steps = item.integer("steps", s.common.steps, 1, std::numeric_limits<std::int64_t>::max());
    auto keys = item.child("keys");
    if (keys.node() && keys.node().IsMap() && keys.node().size() > 0) {
      for (const auto& k : keys.node()) {
        const auto name = k.first.as<std::string>();
        const auto& owned = campaign_owned_run_keys();
        if (std::find(owned.begin(), owned.end(), name) != owned.end()) {
          keys.fail(name, k.second.IsScalar() ? k.second.Scalar() : "<a map>", "any method key except the campaign's",
                    "is set by the campaign for every run");
        }
      }
      YAML::Emitter out;
      out << keys.node();
      c.keys_yaml = out.c_str();
    }
    item.finish();
    s.cases.push_back(std::move(c));
  }
  return s;
}

ExtremeScene load_extreme_scene(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "<file>", path.string(), "an existing, readable scene", "cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return read_extreme_scene(text.str(), path.string(), path.parent_path());
}

ExtremePlan plan_extremes(const ExtremeScene& scene) {
  ExtremePlan plan;
  std::map<std::string, std::size_t> references;  // scene text -> run
  for (const auto& c : scene.cases) {
    for (int reference = 0; reference < 2; ++reference) {
      const double conc = reference ? 0.0 : c.concentration;
      const std::string tag = c.name + (reference ? "-reference" : "");
      auto runs = plan_runs(single(scene, c, conc, tag));
      RunSpec run = runs.front();  // one method, one concentration, one realization
      if (scene.common.methods.size() > 1) {
        throw InputError(scene.common.file, "methods", "<several>", "one method", "a scene of extreme cases takes one");
      }
      run.group = tag;
      run.file = tag + ".h5";
      run.label = tag;
      read_scene_of(run, run.scene.text, scene.common.file);  // errors name the case
      if (reference) {
        const auto found = references.find(run.scene.text);
        if (found != references.end()) {
          plan.reference_run.push_back(found->second);
          continue;
        }
      }
      run.index = plan.runs.size();
      if (reference) {
        references[run.scene.text] = run.index;
        plan.reference_run.push_back(run.index);
      } else {
        plan.case_run.push_back(run.index);
      }
      plan.runs.push_back(run);
    }
  }
  return plan;
}

ExtremeOutcome run_extremes(const ExtremeScene& scene, const CampaignControl& control) {
  register_methods();
  const auto plan = plan_extremes(scene);
  const auto& common = scene.common;
  const auto dir = runs_directory(common);
  std::filesystem::create_directories(dir);
  CampaignLock lock(common.output_directory / (common.name + ".lock"));

  // Which runs still have to run (the same rules as a campaign: finished kept, unfinished
  // resumed, failed kept unless retried).
  std::deque<std::size_t> queue;
  for (const auto& run : plan.runs) {
    const auto path = dir / run.file;
    bool done = false;
    if (std::filesystem::exists(path)) {
      const auto f = h5::File::open_read(path);
      const auto status = f.read_string("/status");
      done = status == "finished" || (status == "failed" && !control.retry_failed);
    } else {
      done = std::filesystem::exists(detail::failure_marker(path)) && !control.retry_failed;
    }
    if (!done) queue.push_back(run.index);
  }
  std::atomic<bool> stop{false};
  bool stopping = false;
  {
    const int cores = control.cores > 0 ? control.cores : hardware_cores();
    hbool_t safe = 0;
    const bool threads_ok = H5is_library_threadsafe(&safe) >= 0 && safe;  // as campaign.cpp
    detail::LocalPool pool(plan.runs, dir, threads_ok ? std::max(1, cores / common.threads_per_run) : 1,
                           [&stop] { return stop.load(); });
    const auto total = plan.runs.size();
    std::size_t ended = total - queue.size();
    const std::size_t ended_before = ended;
    const auto started = std::chrono::steady_clock::now();
    auto last = started;
    while (true) {
      if (!stopping && control.stop_requested && control.stop_requested()) stopping = stop = true;
      while (!stopping && pool.free_slots() > 0 && !queue.empty()) {
        pool.start(queue.front());
        queue.pop_front();
      }
      ended += pool.reap().size();
      if (control.progress && std::chrono::steady_clock::now() - last > std::chrono::seconds(1)) {
        last = std::chrono::steady_clock::now();
        CampaignProgress p;
        p.total = total;
        p.finished = ended;
        double in_flight = 0;
        for (const auto& r : pool.running()) {
          in_flight += r.fraction;
          p.running_labels.push_back(plan.runs[r.index].label + " " + g(100 * r.fraction, 3) + "%");
        }
        p.running = p.running_labels.size();
        p.fraction_done = (static_cast<double>(ended) + in_flight) / static_cast<double>(total);
        p.elapsed_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        const double done_now = static_cast<double>(ended - ended_before) + in_flight;
        if (done_now > 0.02 && p.elapsed_seconds > 2) {
          p.eta_seconds = (static_cast<double>(total - ended) - in_flight) * p.elapsed_seconds / done_now;
        }
        control.progress(p);
      }
      if (pool.idle() && (queue.empty() || stopping)) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

  // Judge every case.
  ExtremeOutcome out;
  out.stopped = stopping;
  out.complete = true;
  const auto law = closure::make("maron-pierce", 0.77, 2.0);
  for (std::size_t k = 0; k < scene.cases.size(); ++k) {
    ExtremeResult r;
    r.spec = scene.cases[k];
    const auto& run = plan.runs[plan.case_run[k]];
    const auto& ref = plan.runs[plan.reference_run[k]];
    const auto path = dir / run.file, ref_path = dir / ref.file;
    r.mu_r_maron_pierce = r.spec.concentration < 0.77 ? law->relative_viscosity(r.spec.concentration) : nan;
    r.mu_s = r.mu_s_stderr = r.mu0 = r.mu0_stderr = r.mu_r = r.mu_r_stderr = r.reynolds = r.temperature_ratio = nan;
    const auto marker = detail::failure_marker(path);
    if (!std::filesystem::exists(path)) {
      r.status = std::filesystem::exists(marker) ? "failed" : "pending";
      r.message = std::filesystem::exists(marker) ? [&] {
        std::ifstream in(marker);
        std::string line;
        std::getline(in, line);
        return line;
      }() : "not run yet";
      r.verdict = r.status == "failed" ? "stopped with a message (no result file)" : "not run";
      if (r.status == "pending") out.complete = false;
      out.results.push_back(r);
      continue;
    }
    const auto rec = read_run_record(path, run);
    r.status = rec.status;
    r.message = rec.message;
    r.steps = rec.steps;
    r.discs = rec.discs;
    r.cpu_seconds = rec.cpu_seconds();
    r.mu_s = rec.viscosity;
    r.mu_s_stderr = rec.viscosity_stderr;
    r.reynolds = rec.reynolds;
    {
      const auto f = h5::File::open_read(path);
      const std::string m = "/parameters/" + run.method;
      if (f.has_attribute(m, "temperature") && f.attribute_double(m, "temperature") > 0) {
        r.temperature_ratio = rec.temperature / f.attribute_double(m, "temperature");
      }
    }
    if (rec.status != "finished") {
      if (rec.status != "failed") out.complete = false;
      r.verdict = rec.status == "failed" ? "stopped with a message" : "unfinished";
      out.results.push_back(r);
      continue;
    }
    if (std::filesystem::exists(ref_path)) {
      const auto rr = read_run_record(ref_path, ref);
      if (rr.status == "finished") {
        r.mu0 = rr.viscosity;
        r.mu0_stderr = rr.viscosity_stderr;
        r.mu_r = r.mu_s / r.mu0;
        r.mu_r_stderr = r.mu_r * std::hypot(r.mu_s_stderr / r.mu_s, r.mu0_stderr / r.mu0);
      }
    }
    std::string problems;
    const auto problem = [&problems](const std::string& p) { problems += (problems.empty() ? "" : "; ") + p; };
    if (!rec.steady) problem("no reliable steady state in the v_av series");
    if (!(std::isfinite(r.mu_s) && r.mu_s > 0 && std::isfinite(r.mu_s_stderr) && r.mu_s_stderr > 0)) {
      problem("mu_s or its error not finite and positive");
    }
    if (std::isfinite(r.mu_r) && r.mu_r + 3 * r.mu_r_stderr < 1.0) problem("mu_r < 1 by more than 3 standard errors");
    if (!std::isfinite(r.mu_r)) problem("no mu0 (the reference run did not finish)");
    if (std::isfinite(r.temperature_ratio) && (r.temperature_ratio > 2 || r.temperature_ratio < 0.5)) {
      problem("temperature " + g(r.temperature_ratio, 3) + " x the thermostat's target");
    }
    if (std::isfinite(r.reynolds) && r.reynolds > 500) problem("Re = " + g(r.reynolds, 3) + " > 500: not laminar");
    r.sane = problems.empty();
    r.verdict = r.sane ? "sane" : problems;
    out.results.push_back(r);
  }

  std::ostringstream text, csv;
  text << "extreme cases " << common.name << " (" << common.methods.front()
       << "; N and steps per case, each with a pure-fluid reference run of the same N and steps)\n";
  char line[1024];
  std::snprintf(line, sizeof line, "%-22s %-9s %6s %7s %5s %11s %9s %8s %8s %8s %7s %6s  %s\n", "case", "status", "N",
                "steps", "c", "mu_s", "stderr", "mu_r", "stderr", "MP 0.77", "Re", "T/T0", "verdict");
  text << line;
  csv << "case,what,status,fluid_particles,planned_steps,concentration,mu_s,mu_s_stderr,mu0,mu0_stderr,mu_r,mu_r_stderr,mu_r_maron_pierce_0.77,"
         "reynolds,temperature_ratio,steps,discs,cpu_seconds,sane,verdict,message\n";
  for (const auto& r : out.results) {
    std::snprintf(line, sizeof line, "%-22s %-9s %6lld %7lld %5.2f %11.5g %9.3g %8.4g %8.3g %8.4g %7.3g %6.3g  %s\n",
                  r.spec.name.c_str(), r.status.c_str(), static_cast<long long>(r.spec.fluid_particles),
                  static_cast<long long>(r.spec.steps), r.spec.concentration, r.mu_s, r.mu_s_stderr, r.mu_r,
                  r.mu_r_stderr, r.mu_r_maron_pierce, r.reynolds, r.temperature_ratio, r.verdict.c_str());
    text << line;
    if (r.status == "failed") text << "    message: " << r.message << "\n";
    auto quoted = [](std::string s) {
      for (auto& ch : s) {
        if (ch == '"') ch = '\'';
        if (ch == '\n') ch = ' ';
      }
      return "\"" + s + "\"";
    };
    std::snprintf(line, sizeof line, "%s,%s,%s,%lld,%lld,%.4g,%.8g,%.4g,%.8g,%.4g,%.6g,%.4g,%.6g,%.4g,%.4g,%lld,%lld,%.4g,%d,%s,%s\n",
                  r.spec.name.c_str(), quoted(r.spec.what).c_str(), r.status.c_str(),
                  static_cast<long long>(r.spec.fluid_particles), static_cast<long long>(r.spec.steps),
                  r.spec.concentration, r.mu_s,
                  r.mu_s_stderr, r.mu0, r.mu0_stderr, r.mu_r, r.mu_r_stderr, r.mu_r_maron_pierce, r.reynolds,
                  r.temperature_ratio, static_cast<long long>(r.steps), static_cast<long long>(r.discs),
                  r.cpu_seconds, r.sane ? 1 : 0, quoted(r.verdict).c_str(), quoted(r.message).c_str());
    csv << line;
  }
  out.text = text.str();
  out.report = common.output_directory / (common.name + ".txt");
  out.csv = common.output_directory / (common.name + ".csv");
  write_text_atomically(out.report, out.text);
  write_text_atomically(out.csv, csv.str());
  return out;
}

}  // namespace suspension::campaign
