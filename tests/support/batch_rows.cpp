#include "support/batch_rows.h"

#include <chrono>
#include <exception>
#include <filesystem>
#include <thread>

#include "batch/batch_csv.h"

namespace hypark::test {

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
