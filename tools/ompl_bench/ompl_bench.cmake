# The side-by-side benchmark against OMPL (tools/ompl_bench/). OMPL is a peer
# we measure against, never a dependency of hypark: without Debian's
# libompl-dev this builds nothing (tools/test.sh installs it, so CI builds and
# tests the harness).
find_package(ompl QUIET)
if(ompl_FOUND OR OMPL_FOUND)
  file(GLOB OMPL_BENCH_SRCS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/ompl_bench/*.cpp)
  list(FILTER OMPL_BENCH_SRCS EXCLUDE REGEX ".*/bench_ompl\\.cpp$")
  add_library(hypark_ompl_bench STATIC ${OMPL_BENCH_SRCS})
  target_include_directories(hypark_ompl_bench PUBLIC ${CMAKE_SOURCE_DIR}/tools ${OMPL_INCLUDE_DIRS})
  # Only libompl.so, the first of OMPL_LIBRARIES: the rest name Boost's -dev
  # libraries, which libompl-dev does not pull in and libompl.so links itself.
  list(GET OMPL_LIBRARIES 0 HYPARK_OMPL_LIBRARY)
  # The layers the harness uses: SUMO runs of generated lots, SVG charts, the problem classes.
  target_link_libraries(hypark_ompl_bench PUBLIC hypark_generate hypark_render hypark_problems hypark_path_checker
                        ${HYPARK_OMPL_LIBRARY})
  add_executable(bench_ompl ${CMAKE_SOURCE_DIR}/tools/ompl_bench/bench_ompl.cpp)
  target_link_libraries(bench_ompl PRIVATE hypark_ompl_bench)
  target_compile_definitions(bench_ompl PRIVATE HYPARK_DEFAULT_TPCAP_DIR="${HYPARK_TPCAP_DIR}"
                             HYPARK_SCENARIOS_DIR="${CMAKE_SOURCE_DIR}/sumo_scenarios")
  add_executable(test_ompl_bench ${CMAKE_SOURCE_DIR}/tests/ompl_bench/ompl_bench_test.cpp)
  target_link_libraries(test_ompl_bench PRIVATE hypark_ompl_bench hypark_test_tpcap_dir GTest::gtest_main)
  target_compile_definitions(test_ompl_bench PRIVATE BENCH_OMPL_BINARY="$<TARGET_FILE:bench_ompl>")
  add_dependencies(test_ompl_bench bench_ompl)
  gtest_discover_tests(test_ompl_bench DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  message(STATUS "hypark: OMPL ${OMPL_VERSION} found, building bench_ompl")
else()
  message(STATUS "hypark: OMPL not found (apt-get install libompl-dev), bench_ompl not built")
endif()
