#include "sumo_commands/batch_command.h"

#include <unistd.h>

#include <climits>
#include <filesystem>
#include <iostream>

#include "batch/batch_merge.h"
#include "batch/batch_runner.h"
#include "batch/shard_manifest.h"
#include "io/batch_spec_reader.h"
#include "io/exit_codes.h"
#include "io/input_error.h"

namespace hypark {

CLI::App* addBatchCommand(CLI::App& app, BatchCommandOptions& o) {
  CLI::App* cmd = app.add_subcommand("batch", "Run many scenarios, seeds and planner settings; one results table");
  cmd->add_option("spec", o.spec_file, "the batch spec (protobuf text format, message hypark.pb.BatchSpec)")
      ->required();
  cmd->add_option("--output", o.output, "the output folder (overrides the spec's)");
  cmd->add_option("--jobs", o.jobs, "runs at a time (overrides the spec's)")->check(CLI::Range(1, 256));
  cmd->add_option("--shard", o.shard, "I/N: run only the runs whose index % N == I (0 <= I < N)");
  cmd->add_flag("--check", o.check_only, "read the spec and print its run count and digest; run nothing");
  return cmd;
}

CLI::App* addMergeCommand(CLI::App& app, BatchCommandOptions& o) {
  CLI::App* cmd = app.add_subcommand("merge", "Combine the output folders of batch shards into one");
  cmd->add_option("folders", o.merge_folders, "the shard output folders")->required();
  cmd->add_option("--output", o.output, "the merged output folder")->required();
  cmd->add_option("--spec", o.merge_spec, "the batch spec the shards must be of (default: the first folder's)");
  cmd->add_flag("--allow-partial", o.allow_partial, "merge even when runs are missing; summary.md says how many");
  return cmd;
}

namespace {

namespace fs = std::filesystem;

std::string selfPath() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "hypark";
  buf[n] = '\0';
  return buf;
}

BatchShard parseShard(const std::string& text) {
  BatchShard s;
  if (text.empty()) return s;
  const auto slash = text.find('/');
  try {
    std::size_t used = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    s.part = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("part");
    s.count = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("count");
  } catch (const std::exception&) {
    throw InputError("--shard \"" + text + "\": expected I/N, e.g. 0/4");
  }
  if (s.count < 1 || s.part < 0 || s.part >= s.count)
    throw InputError("--shard \"" + text + "\": I must be in 0..N-1 and N >= 1");
  return s;
}

}  // namespace

int runBatchCommand(const BatchCommandOptions& o) {
  BatchSpec spec;
  BatchOptions run;
  try {
    spec = readBatchSpec(o.spec_file);
    if (o.check_only) {
      const std::vector<BatchRunPlan> runs = planBatchRuns(spec);
      std::cout << o.spec_file << ": " << runs.size() << " runs, sha256 " << batchSpecDigest(spec, runs) << "\n";
      return kExitOk;
    }
    run.spec_file = fs::absolute(o.spec_file).string();
    run.output = o.output.empty() ? spec.output : o.output;
    run.jobs = o.jobs.value_or(spec.jobs);
    run.time_limit_s = spec.time_limit_s;
    run.shard = parseShard(o.shard);
    run.hypark_binary = selfPath();
    if (run.output.empty()) throw InputError(o.spec_file + ": no output folder (give output in the spec or --output)");
  } catch (const InputError& e) {
    std::cerr << "hypark batch: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::vector<BatchRow> rows;
  try {
    rows = runBatch(spec, run);
  } catch (const InputError& e) {
    std::cerr << "hypark batch: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "hypark batch: " << e.what() << "\n";
    return kExitOutputError;
  }
  if (const int sig = batchStopSignal()) {
    std::cerr << "hypark batch: interrupted; " << rows.size() << " finished runs are in " << run.output
              << "/results.csv (run the same command again to resume)\n";
    return 128 + sig;
  }
  std::cout << "batch: " << rows.size() << " runs in " << run.output << "/results.csv, summary in " << run.output
            << "/summary.md\n";
  return kExitOk;
}

int runMergeCommand(const BatchCommandOptions& o) {
  try {
    const MergeResult merged = mergeBatches(
        {.folders = o.merge_folders, .output = o.output, .spec_file = o.merge_spec, .allow_partial = o.allow_partial});
    std::cout << "merge: " << merged.rows.size() << " runs in " << o.output << "/results.csv";
    if (static_cast<int>(merged.rows.size()) < merged.runs_total)
      std::cout << " (partial: " << merged.rows.size() << " of " << merged.runs_total << " runs)";
    std::cout << "\n";
  } catch (const IncompleteMerge& e) {
    std::cerr << "hypark merge: " << e.what() << "\n";
    return kExitIncompleteMerge;
  } catch (const InputError& e) {
    std::cerr << "hypark merge: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "hypark merge: " << e.what() << "\n";
    return kExitOutputError;
  }
  return kExitOk;
}

}  // namespace hypark
