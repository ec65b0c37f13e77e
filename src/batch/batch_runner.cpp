#include "batch/batch_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include <type_traits>

#include "batch/batch_csv.h"
#include "batch/batch_report.h"
#include "batch/shard_manifest.h"
#include "core/number_format.h"
#include "generate/lot_generator.h"
#include "io/batch_spec_reader.h"
#include "io/exit_codes.h"
#include "io/input_error.h"
#include "io/lot_outcome_json.h"
#include "io/outcome_json.h"
#include "io/output_file.h"
#include "scenario/planner_setting_fields.h"

namespace hypark {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void onStopSignal(int sig) { g_stop_signal = sig; }

std::string paramsKey(const LotFamilyParams& p) {
  std::ostringstream s;
  s << p.layout << ",rows=" << p.rows << ",spaces=" << p.spaces_per_row << ",w=" << p.space_width_m
    << ",l=" << p.space_length_m << ",aisle=" << p.aisle_width_m << ",occ=" << p.occupancy << ",goal=" << p.goal_space
    << "," << p.maneuver << ",traffic=" << p.traffic_per_hour;
  // Only when set, so the run ids of batches from before the field stay the same (resume, merge).
  if (p.traffic_direction != LotFamilyParams{}.traffic_direction) s << "," << p.traffic_direction;
  // The other maneuvers refuse values of these but the defaults: only whole_lot's key holds them.
  if (p.maneuver == "whole_lot")
    s << ",arrivals=" << p.arrivals_per_hour << ",simulated=" << p.simulated_s << ",stay=" << p.mean_stay_s;
  return s.str();
}

}  // namespace

std::vector<std::string> configRunArgs(const BatchConfig& c) {
  std::vector<std::string> a;
  forEachPlannerSetting([&]<typename T>(const PlannerSettingField<T>& field) {
    const std::optional<T>& v = c.planner.*field.member;
    if (!v) return;
    a.emplace_back(field.flag);
    if constexpr (std::is_same_v<T, int>)
      a.push_back(std::to_string(*v));
    else if constexpr (std::is_same_v<T, double>)
      a.push_back(shortestNumber(*v));  // every digit: the run gets the value itself
    else
      a.push_back(*v);
  });
  a.insert(a.end(), c.extra_args.begin(), c.extra_args.end());
  return a;
}

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string lastNonEmptyLine(const std::string& text) {
  std::istringstream in(text);
  std::string last;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) last = line;
  return last;
}

std::string signalName(int sig) {
  const char* name = ::sigabbrev_np(sig);
  return name ? std::string("SIG") + name : "signal " + std::to_string(sig);
}

/// results.csv, appended one whole row per write().
class CsvAppender {
 public:
  explicit CsvAppender(const std::string& path) : path_(path) {
    const bool fresh = !fs::exists(path);
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw OutputError("cannot write " + path + ": " + std::strerror(errno));
    if (fresh) append(csvHeader());
  }
  ~CsvAppender() {
    if (fd_ >= 0) ::close(fd_);
  }
  CsvAppender(const CsvAppender&) = delete;
  CsvAppender& operator=(const CsvAppender&) = delete;
  void append(const std::string& line) {
    std::size_t done = 0;
    while (done < line.size()) {
      const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
      if (n < 0) {
        if (errno == EINTR) continue;
        throw OutputError("cannot write " + path_ + ": " + std::strerror(errno));
      }
      done += static_cast<std::size_t>(n);
    }
    ::fsync(fd_);
  }

 private:
  std::string path_;
  int fd_{-1};
};

/// Progress on stderr: a bar redrawn in place on a terminal, a line per run otherwise.
class Progress {
 public:
  Progress(int total, int already) : total_(total), done_(already), start_(Clock::now()), tty_(::isatty(2)) {}
  void finished(const BatchRow& row) {
    ++done_;
    ++new_;
    const double minutes = std::chrono::duration<double>(Clock::now() - start_).count() / 60.0;
    const double rate = minutes > 0 ? new_ / minutes : 0.0;
    const double eta_s = rate > 0 ? (total_ - done_) / rate * 60.0 : 0.0;
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(1);
    if (tty_) {
      const int width = 30, filled = total_ > 0 ? width * done_ / total_ : width;
      s << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
        << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << done_ << "/" << total_ << "  " << rate
        << " runs/min  ETA " << static_cast<int>(eta_s) << " s   ";
      if (done_ == total_) s << "\n";
    } else {
      s << "batch: " << done_ << "/" << total_ << " " << row.run_id << ": " << row.status() << " (" << rate
        << " runs/min, ETA " << static_cast<int>(eta_s) << " s)\n";
    }
    std::cerr << s.str() << std::flush;
  }

 private:
  int total_, done_, new_{0};
  Clock::time_point start_;
  bool tty_;
};

struct Child {
  pid_t pid{-1};
  BatchRow row;
  std::string out_file, err_file;
  Clock::time_point started;
};

pid_t spawn(const std::string& binary, const std::vector<std::string>& args, const std::string& out,
            const std::string& err) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(binary.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a run: fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    ::setpgid(0, 0);  // its own group: a timeout kills whatever it started too
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o >= 0) ::dup2(o, 1);
    if (e >= 0) ::dup2(e, 2);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::execv(binary.c_str(), argv.data());
    _exit(127);
  }
  ::setpgid(pid, pid);
  return pid;
}

void finishRow(Child& c, int status, const struct rusage& usage, double limit_s, bool timed_out) {
  c.row.wall_s = std::chrono::duration<double>(Clock::now() - c.started).count();
  c.row.max_rss_kb = usage.ru_maxrss;  // KiB on Linux
  if (timed_out) {
    c.row.abort = RunAbort::Timeout;
    c.row.outcome.reason = "exceeded the time limit of " + shortestNumber(limit_s) + " s";
    return;
  }
  if (WIFSIGNALED(status)) {
    c.row.abort = RunAbort::Crashed;
    c.row.outcome.reason = "killed by " + signalName(WTERMSIG(status));
    return;
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  // A run stopped by a signal from outside (it exits 128 + the signal) is no
  // result either, as if the signal had killed it.
  if (code == kExitSignalBase + SIGINT || code == kExitSignalBase + SIGTERM) {
    c.row.abort = RunAbort::Crashed;
    c.row.outcome.reason = "killed by " + signalName(code - kExitSignalBase);
    return;
  }
  const std::string json_line = lastNonEmptyLine(readFile(c.out_file));
  if ((code == kExitOk || code == kExitNotSolved || code == kExitSimulationError) && !json_line.empty()) {
    if (isLotOutcomeJson(json_line)) {
      try {
        c.row.setLotOutcome(parseLotOutcomeJson(json_line));
      } catch (const InputError& e) {  // an error row naming the field: the run's figures are not to be trusted
        c.row.outcome = RunOutcome{};
        c.row.outcome.reason = "exit " + std::to_string(code) + ": " + e.what();
      }
      return;
    }
    try {
      c.row.outcome = parseOutcomeJson(json_line);
      return;
    } catch (const InputError&) {
      // fall through: an unreadable outcome line is an error row
    }
  }
  c.row.outcome.status = RunStatus::Error;
  const std::string err = lastNonEmptyLine(readFile(c.err_file));
  c.row.outcome.reason = "exit " + std::to_string(code) + (err.empty() ? "" : ": " + err);
}

}  // namespace

void writeBatchResults(const std::string& out, std::vector<BatchRow> rows, int runs_planned) {
  std::sort(rows.begin(), rows.end(), [](const BatchRow& a, const BatchRow& b) { return a.index < b.index; });
  std::string csv = csvHeader();
  for (const BatchRow& r : rows) csv += csvRow(r);
  writeOutputFile((fs::path(out) / "results.csv").string(), csv);
  writeBatchResultsPb((fs::path(out) / "results.pb").string(), rows);
  writeBatchReport(rows, out, fs::path(out).filename().string(), runs_planned);
}

int batchStopSignal() { return g_stop_signal; }

std::vector<BatchRunPlan> planBatchRuns(const BatchSpec& spec) {
  std::vector<BatchRunPlan> runs;
  int index = 0;
  for (const std::string& scenario : spec.scenarios)
    for (const BatchConfig& config : spec.configs)
      for (std::uint64_t seed : spec.seeds)
        runs.push_back({index++, scenario + "|" + config.name + "|seed=" + std::to_string(seed), scenario, "",
                        std::nullopt, 0, seed, &config});
  for (const LotFamilyGrid& family : spec.families)
    for (std::uint64_t seed : spec.seeds) {
      const std::vector<LotFamilyParams> grid = expandFamily(family, seed);
      for (std::size_t combo = 0; combo < grid.size(); ++combo)
        for (const BatchConfig& config : spec.configs)
          runs.push_back(
              {index++,
               family.name + "|" + paramsKey(grid[combo]) + "|" + config.name + "|seed=" + std::to_string(seed), "",
               family.name, grid[combo], static_cast<int>(combo), seed, &config});
    }
  return runs;
}

std::vector<BatchRow> runBatch(const BatchSpec& spec, const BatchOptions& o) {
  if (o.output.empty()) throw InputError("no output folder: give it in the spec (output) or with --output");
  if (o.shard.count < 1 || o.shard.part < 0 || o.shard.part >= o.shard.count)
    throw InputError("--shard " + std::to_string(o.shard.part) + "/" + std::to_string(o.shard.count) +
                     ": the part must be in 0.." + std::to_string(o.shard.count - 1));
  std::error_code ec;
  fs::create_directories(fs::path(o.output) / "logs", ec);
  fs::create_directories(fs::path(o.output) / "work", ec);
  if (ec) throw OutputError("cannot create the output folder " + o.output + ": " + ec.message());

  const std::vector<BatchRunPlan> all = planBatchRuns(spec);
  const ShardManifest manifest = shardManifest(o.spec_file, spec, all, o.shard);
  if (fs::exists(fs::path(o.output) / kShardManifestFile)) {
    const ShardManifest before = readShardManifest(o.output);
    if (before.spec_sha256 != manifest.spec_sha256)
      throw InputError(o.output + " holds a batch of another spec (" + before.spec_file + ", sha256 " +
                       before.spec_sha256.substr(0, 12) + "; this one is " + manifest.spec_sha256.substr(0, 12) +
                       "): give another --output or remove it");
    if (before.shard.part != manifest.shard.part || before.shard.count != manifest.shard.count)
      throw InputError(o.output + " holds shard " + shardText(before.shard) + " of this spec, not " +
                       shardText(manifest.shard) + ": give another --output or remove it");
  }
  writeShardManifest(o.output, manifest);
  std::set<std::string> known;
  for (const BatchRunPlan& r : all) known.insert(r.run_id);

  // Resume: keep every finished row of this spec; an interrupted last line is dropped.
  const std::string csv_path = (fs::path(o.output) / "results.csv").string();
  std::vector<BatchRow> rows;
  if (fs::exists(csv_path)) {
    for (BatchRow& r : readCsvFile(csv_path))
      if (known.count(r.run_id)) rows.push_back(std::move(r));
    std::string clean = csvHeader();
    for (const BatchRow& r : rows) clean += csvRow(r);
    writeOutputFile(csv_path, clean);
  }
  std::set<std::string> done;
  for (const BatchRow& r : rows) done.insert(r.run_id);

  std::vector<const BatchRunPlan*> todo;
  int in_shard = 0;
  for (const BatchRunPlan& r : all) {
    if (r.index % o.shard.count != o.shard.part) continue;
    ++in_shard;
    if (!done.count(r.run_id)) todo.push_back(&r);
  }

  g_stop_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  struct sigaction old_int {
  }, old_term{};
  ::sigaction(SIGINT, &sa, &old_int);
  ::sigaction(SIGTERM, &sa, &old_term);

  CsvAppender csv(csv_path);
  Progress progress(in_shard, in_shard - static_cast<int>(todo.size()));
  std::map<std::string, GeneratedScenario> generated;  // one folder per family combination and seed
  std::vector<Child> running;
  std::size_t next = 0;
  const int jobs = std::max(1, o.jobs);
  auto launch = [&](const BatchRunPlan& r) {
    Child c;
    c.row.index = r.index;
    c.row.run_id = r.run_id;
    c.row.family = r.family;
    c.row.params = r.params;
    c.row.seed = r.seed;
    c.row.config = r.config->name;
    std::string scenario_path = r.scenario;
    c.row.scenario = r.scenario;
    if (r.params) {
      const std::string key = r.family + "|" + paramsKey(*r.params) + "|" + std::to_string(r.seed);
      auto it = generated.find(key);
      if (it == generated.end()) {
        // Named by the combination and seed, so every shard names it alike.
        const std::string dir = (fs::path(o.output) / "scenarios" / r.family /
                                 ("c" + std::to_string(r.combination) + "_seed" + std::to_string(r.seed)))
                                    .string();
        it = generated.emplace(key, generateLotScenario(*r.params, dir)).first;
      }
      scenario_path = it->second.dir;
      c.row.scenario = it->second.name;
      c.row.expected_solvable = it->second.expected_solvable;
    }
    const std::string log_rel = "logs/" + std::to_string(r.index) + ".log";
    c.row.log_file = log_rel;
    c.out_file = (fs::path(o.output) / "work" / (std::to_string(r.index) + ".out")).string();
    c.err_file = (fs::path(o.output) / "work" / (std::to_string(r.index) + ".err")).string();
    std::vector<std::string> args{"run",
                                  scenario_path,
                                  "--seed",
                                  std::to_string(r.seed),
                                  "--json",
                                  "--log",
                                  (fs::path(o.output) / log_rel).string()};
    const std::vector<std::string> extra = configRunArgs(*r.config);
    args.insert(args.end(), extra.begin(), extra.end());
    c.started = Clock::now();
    c.pid = spawn(o.hypark_binary, args, c.out_file, c.err_file);
    running.push_back(std::move(c));
  };
  auto record = [&](Child& c) {
    csv.append(csvRow(c.row));
    progress.finished(c.row);
    rows.push_back(c.row);
    std::remove(c.out_file.c_str());
    std::remove(c.err_file.c_str());
  };

  while ((next < todo.size() || !running.empty()) && g_stop_signal == 0) {
    while (next < todo.size() && static_cast<int>(running.size()) < jobs && g_stop_signal == 0) {
      try {
        launch(*todo[next]);
      } catch (const std::exception& e) {  // the scenario could not be generated: a row, not an abort
        Child failed;
        failed.row.index = todo[next]->index;
        failed.row.run_id = todo[next]->run_id;
        failed.row.family = todo[next]->family;
        failed.row.params = todo[next]->params;
        failed.row.seed = todo[next]->seed;
        failed.row.config = todo[next]->config->name;
        failed.row.outcome.status = RunStatus::Error;
        failed.row.outcome.reason = e.what();
        record(failed);
      }
      ++next;
    }
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      struct rusage usage {};
      const pid_t got = ::wait4(it->pid, &status, WNOHANG, &usage);
      const double age = std::chrono::duration<double>(Clock::now() - it->started).count();
      if (got == it->pid) {
        finishRow(*it, status, usage, o.time_limit_s, false);
      } else if (age > o.time_limit_s) {
        ::kill(-it->pid, SIGKILL);
        ::wait4(it->pid, &status, 0, &usage);
        finishRow(*it, status, usage, o.time_limit_s, true);
      } else {
        ++it;
        continue;
      }
      record(*it);
      it = running.erase(it);
      reaped = true;
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (g_stop_signal != 0) {
    // Interrupted: the running children go, their runs are not rows.
    for (Child& c : running) {
      ::kill(-c.pid, SIGKILL);
      int status = 0;
      ::waitpid(c.pid, &status, 0);
    }
  }
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  writeBatchResults(o.output, rows, in_shard);
  return rows;
}

}  // namespace hypark
