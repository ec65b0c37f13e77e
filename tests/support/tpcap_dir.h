#pragma once

#include <string>

namespace hypark::test {

/// Folder of the public TPCAP cases: $HYPARK_TPCAP_DIR, else ../shared/benchmarks/tpcap.
std::string tpcapDir();
/// Path of CaseN.csv in that folder.
std::string tpcapCase(int n);

}  // namespace hypark::test
