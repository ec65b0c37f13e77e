#include "batch/batch_merge.h"

#include <filesystem>
#include <map>
#include <set>

#include "batch/batch_csv.h"
#include "batch/batch_runner.h"
#include "batch/shard_manifest.h"
#include "io/batch_spec_reader.h"
#include "io/input_error.h"

namespace hypark {

namespace {

namespace fs = std::filesystem;

/// "3, 7, 11" or, past `shown` indices, "3, 7, 11, … (25 runs)".
std::string indexList(const std::vector<int>& indices, std::size_t shown = 8) {
  std::string s;
  for (std::size_t i = 0; i < indices.size() && i < shown; ++i) s += (i ? ", " : "") + std::to_string(indices[i]);
  if (indices.size() > shown) s += ", … (" + std::to_string(indices.size()) + " runs)";
  return s;
}

struct Shard {
  std::string folder;
  ShardManifest manifest;
};

/// The given folders, read and checked against one spec.
struct ShardSet {
  std::vector<Shard> shards;
  std::vector<std::string> absent;  ///< given folders that do not exist
  std::string digest;               ///< the spec's
  std::string digest_from;          ///< where the digest came from: --spec, or the first folder
  int runs_total{0};
};

/// The folders' manifests, each checked against the spec's digest. A folder
/// that does not exist is a shard that never started: its runs are missing.
ShardSet readShards(const MergeOptions& o) {
  ShardSet set;
  std::set<std::string> seen;
  for (const std::string& folder : o.folders) {
    if (!seen.insert(fs::weakly_canonical(folder).string()).second) throw InputError(folder + " is given twice");
    if (!fs::exists(folder))
      set.absent.push_back(folder);
    else
      set.shards.push_back({folder, readShardManifest(folder)});
  }
  if (!o.spec_file.empty()) {
    const BatchSpec spec = readBatchSpec(o.spec_file);
    const std::vector<BatchRunPlan> runs = planBatchRuns(spec);
    set.digest = batchSpecDigest(spec, runs);
    set.runs_total = static_cast<int>(runs.size());
    set.digest_from = o.spec_file;
  } else if (!set.shards.empty()) {
    set.digest = set.shards.front().manifest.spec_sha256;
    set.runs_total = set.shards.front().manifest.runs_total;
    set.digest_from = set.shards.front().folder;
  } else {
    throw InputError("none of the folders exists (" + o.folders.front() + (o.folders.size() > 1 ? ", …" : "") + ")");
  }
  for (const Shard& s : set.shards)
    if (s.manifest.spec_sha256 != set.digest)
      throw InputError(s.folder + " is a shard of another spec (" + s.manifest.spec_file + ", sha256 " +
                       s.manifest.spec_sha256.substr(0, 12) + "; " + set.digest_from + " is " +
                       set.digest.substr(0, 12) + "): leave it out of the merge");
  return set;
}

}  // namespace

MergeResult mergeBatches(const MergeOptions& o) {
  if (o.folders.empty()) throw InputError("no shard folders to merge");
  // An output that cannot be made is found before the folders are read; an
  // empty folder is all a refused merge leaves.
  std::error_code ec;
  fs::create_directories(fs::path(o.output) / "logs", ec);
  if (ec) throw OutputError("cannot create the output folder " + o.output + ": " + ec.message());
  const ShardSet set = readShards(o);
  const std::vector<Shard>& shards = set.shards;
  const std::vector<std::string>& absent = set.absent;
  MergeResult result;
  result.runs_total = set.runs_total;

  // Every row once, each in the shard its folder says it has.
  std::map<int, std::string> holder;  // run index -> the folder whose row it is
  std::vector<std::pair<const Shard*, BatchRow>> taken;
  for (const Shard& s : shards) {
    const std::set<int> mine(s.manifest.run_indices.begin(), s.manifest.run_indices.end());
    for (BatchRow& r : readCsvFile((fs::path(s.folder) / "results.csv").string())) {
      if (!mine.count(r.index))
        throw InputError(s.folder + "/results.csv: run " + std::to_string(r.index) + " (" + r.run_id +
                         ") is not a run of its shard " + shardText(s.manifest.shard));
      const auto [at, fresh] = holder.emplace(r.index, s.folder);
      if (!fresh)
        throw InputError("run " + std::to_string(r.index) + " (" + r.run_id + ") is in both " + at->second + " and " +
                         s.folder + ": give each shard once");
      taken.emplace_back(&s, std::move(r));
    }
  }

  // What is missing, by the shard that should have had it.
  std::map<std::pair<int, int>, std::vector<int>> missing;  // (count, part) -> indices
  std::map<std::pair<int, int>, std::string> folder_of;
  for (const Shard& s : shards) folder_of[{s.manifest.shard.count, s.manifest.shard.part}] = s.folder;
  std::map<int, const Shard*> claimed;  // run index -> the shard whose manifest lists it
  for (const Shard& s : shards)
    for (int i : s.manifest.run_indices) claimed.emplace(i, &s);
  // Runs no folder claims are named by the shard they would be in.
  const int count = shards.empty() ? static_cast<int>(o.folders.size()) : shards.front().manifest.shard.count;
  int missing_runs = 0;
  for (int i = 0; i < result.runs_total; ++i) {
    if (holder.count(i)) continue;
    ++missing_runs;
    const auto c = claimed.find(i);
    const BatchShard shard = c != claimed.end() ? c->second->manifest.shard : BatchShard{i % count, count};
    missing[{shard.count, shard.part}].push_back(i);
  }
  if (missing_runs > 0 && !o.allow_partial) {
    std::string what;
    for (const auto& [key, indices] : missing) {
      const auto f = folder_of.find(key);
      what += std::string(what.empty() ? "" : "; ") + "shard " + shardText({key.second, key.first}) + " (" +
              (f != folder_of.end() ? f->second : "no folder of it") + "): runs " + indexList(indices);
    }
    if (!absent.empty()) {
      what += "; folders that do not exist: ";
      for (std::size_t i = 0; i < absent.size(); ++i) what += (i ? ", " : "") + absent[i];
    }
    throw IncompleteMerge(std::to_string(missing_runs) + " of " + std::to_string(result.runs_total) +
                          " runs are missing: " + what + " (finish those shards, or merge with --allow-partial)");
  }

  for (const Shard& s : shards)
    if (fs::exists(fs::path(s.folder) / "scenarios"))
      fs::copy(fs::path(s.folder) / "scenarios", fs::path(o.output) / "scenarios",
               fs::copy_options::recursive | fs::copy_options::skip_existing, ec);
  for (auto& [shard, row] : taken) {
    const fs::path log = fs::path(shard->folder) / row.log_file;
    if (!row.log_file.empty() && fs::exists(log))
      fs::copy_file(log, fs::path(o.output) / row.log_file, fs::copy_options::overwrite_existing, ec);
    result.rows.push_back(std::move(row));
  }
  writeBatchResults(o.output, result.rows, result.runs_total);
  if (missing_runs == 0 && !shards.empty()) {
    // Complete: the merged folder is itself the whole batch, and can be merged again.
    ShardManifest whole = shards.front().manifest;
    whole.shard = {0, 1};
    whole.run_indices.clear();
    for (int i = 0; i < result.runs_total; ++i) whole.run_indices.push_back(i);
    writeShardManifest(o.output, whole);
  }
  return result;
}

}  // namespace hypark
