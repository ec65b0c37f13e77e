#include "support/hypark_command.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "batch/batch_csv.h"

namespace hypark::test {

CommandRun runHypark(const std::string& args) {
  const std::string err_file = tempPath("hypark_err");
  const std::string cmd = std::string(HYPARK_BINARY) + " " + args + " 2>" + err_file;
  CommandRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream in(err_file);
  r.err.assign(std::istreambuf_iterator<char>(in), {});
  std::filesystem::remove(err_file);
  return r;
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))).string();
}

void waitForBatchRows(const std::string& csv, std::size_t rows, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    try {
      if (std::filesystem::exists(csv) && readCsvFile(csv).size() >= rows) return;
    } catch (const std::exception&) {
      // created, its header not written yet
    }
  }
}

}  // namespace hypark::test
