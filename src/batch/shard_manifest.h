#pragma once

#include <string>
#include <vector>

#include "batch/batch_runner.h"

namespace hypark {

/// What a batch output folder is a part of, written by `hypark batch` as
/// `shard.json` before its first run: the spec (its file and a SHA-256 of
/// its canonical content), the number of runs of the whole spec, the shard
/// (I/N; 0/1 for an unsharded batch) and the indices of the runs in it.
/// `hypark merge` reads it to know which runs the merged result must hold.
struct ShardManifest {
  std::string spec_file;
  std::string spec_sha256;  ///< batchSpecDigest of the spec, 64 hex digits
  int runs_total{0};        ///< runs of the whole spec
  BatchShard shard;
  std::vector<int> run_indices;  ///< of this shard, ascending
};

/// The file name of the manifest inside an output folder.
inline constexpr const char* kShardManifestFile = "shard.json";

/// SHA-256 (OpenSSL) of what decides the spec's results: every planned run
/// (index, run id, scenario, seed and the `hypark run` flags of its
/// configuration) and the time limit. Not the jobs or the output folder,
/// which change how a batch runs, not what it computes.
std::string batchSpecDigest(const BatchSpec& spec, const std::vector<BatchRunPlan>& runs);

/// The manifest of shard `shard` of `spec`'s runs.
ShardManifest shardManifest(const std::string& spec_file, const BatchSpec& spec, const std::vector<BatchRunPlan>& runs,
                            const BatchShard& shard);

/// Writes `m` to `folder`/shard.json (atomically). Throws OutputError naming the file.
void writeShardManifest(const std::string& folder, const ShardManifest& m);

/// Reads `folder`/shard.json; throws InputError naming the file and what is
/// wrong (missing, unreadable, a field missing or out of range).
ShardManifest readShardManifest(const std::string& folder);

/// "I/N", e.g. "1/4".
std::string shardText(const BatchShard& s);

}  // namespace hypark
