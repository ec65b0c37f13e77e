#include "batch/shard_manifest.h"

#include <openssl/evp.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/number_format.h"
#include "io/input_error.h"
#include "io/output_file.h"

namespace hypark {

namespace {

namespace fs = std::filesystem;

std::string sha256Hex(const std::string& text) {
  const std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1 ||
      EVP_DigestUpdate(ctx.get(), text.data(), text.size()) != 1 || EVP_DigestFinal_ex(ctx.get(), digest, &size) != 1)
    throw std::runtime_error("cannot compute the spec's SHA-256 (OpenSSL failed)");
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < size; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

}  // namespace

std::string shardText(const BatchShard& s) { return std::to_string(s.part) + "/" + std::to_string(s.count); }

std::string batchSpecDigest(const BatchSpec& spec, const std::vector<BatchRunPlan>& runs) {
  // One line per run, fields separated by a tab (no run id or path holds one).
  std::string text = "hypark batch spec v1\ntime_limit_s\t" + shortestNumber(spec.time_limit_s) + "\n";
  for (const BatchRunPlan& r : runs) {
    text += std::to_string(r.index) + "\t" + r.run_id + "\t" + r.scenario + "\t" + std::to_string(r.seed);
    for (const std::string& a : configRunArgs(*r.config)) text += "\t" + a;
    text += "\n";
  }
  return sha256Hex(text);
}

ShardManifest shardManifest(const std::string& spec_file, const BatchSpec& spec, const std::vector<BatchRunPlan>& runs,
                            const BatchShard& shard) {
  ShardManifest m{.spec_file = spec_file,
                  .spec_sha256 = batchSpecDigest(spec, runs),
                  .runs_total = static_cast<int>(runs.size()),
                  .shard = shard,
                  .run_indices = {}};
  for (const BatchRunPlan& r : runs)
    if (r.index % shard.count == shard.part) m.run_indices.push_back(r.index);
  return m;
}

void writeShardManifest(const std::string& folder, const ShardManifest& m) {
  const nlohmann::ordered_json j = {{"spec_file", m.spec_file},
                                    {"spec_sha256", m.spec_sha256},
                                    {"runs_total", m.runs_total},
                                    {"shard", shardText(m.shard)},
                                    {"run_indices", m.run_indices}};
  const std::string path = (fs::path(folder) / kShardManifestFile).string();
  try {
    writeOutputFile(path, j.dump(1) + "\n");
  } catch (const std::runtime_error& e) {
    throw OutputError(e.what());
  }
}

ShardManifest readShardManifest(const std::string& folder) {
  const std::string path = (fs::path(folder) / kShardManifestFile).string();
  std::ifstream in(path);
  if (!in)
    throw InputError(folder + ": no " + kShardManifestFile +
                     " (not a hypark batch output folder, or one written before batches recorded their spec: run "
                     "the same hypark batch command into it again to resume and write it)");
  std::stringstream text;
  text << in.rdbuf();
  auto bad = [&](const std::string& what) { return InputError(path + ": " + what); };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("not JSON: ") + e.what());
  }
  ShardManifest m;
  try {
    m.spec_file = j.at("spec_file").get<std::string>();
    m.spec_sha256 = j.at("spec_sha256").get<std::string>();
    m.runs_total = j.at("runs_total").get<int>();
    const std::string shard = j.at("shard").get<std::string>();
    const auto slash = shard.find('/');
    if (slash == std::string::npos) throw bad("shard \"" + shard + "\" is not I/N");
    m.shard = {std::stoi(shard.substr(0, slash)), std::stoi(shard.substr(slash + 1))};
    m.run_indices = j.at("run_indices").get<std::vector<int>>();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw bad(std::string("a field is missing or of the wrong type: ") + e.what());
  }
  if (m.spec_sha256.size() != 64) throw bad("spec_sha256 \"" + m.spec_sha256 + "\" is not 64 hex digits");
  if (m.shard.count < 1 || m.shard.part < 0 || m.shard.part >= m.shard.count)
    throw bad("shard \"" + shardText(m.shard) + "\": I must be in 0..N-1");
  for (int i : m.run_indices)
    if (i < 0 || i >= m.runs_total || i % m.shard.count != m.shard.part)
      throw bad("run index " + std::to_string(i) + " is not a run of shard " + shardText(m.shard) + " of " +
                std::to_string(m.runs_total) + " runs");
  return m;
}

}  // namespace hypark
