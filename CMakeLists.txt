cmake_minimum_required(VERSION 3.22)
project(hypark VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

# ---- dependencies: each names the Debian package that provides it ----------
macro(hypark_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "hypark: ${what} not found. Install the Debian package: sudo apt-get install ${package}")
  endif()
endmacro()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 QUIET NO_MODULE)
hypark_require(Eigen3_FOUND "Eigen3" libeigen3-dev)
find_package(fcl QUIET)
hypark_require(fcl_FOUND "FCL (Flexible Collision Library)" libfcl-dev)
find_package(Protobuf QUIET)
hypark_require(Protobuf_FOUND "Protobuf" "libprotobuf-dev protobuf-compiler")
if(NOT Protobuf_PROTOC_EXECUTABLE)
  message(FATAL_ERROR "hypark: protoc not found. Install the Debian package: sudo apt-get install protobuf-compiler")
endif()
find_package(GTest QUIET)
hypark_require(GTest_FOUND "GoogleTest" libgtest-dev)
find_package(CLI11 QUIET CONFIG)
hypark_require(CLI11_FOUND "CLI11" libcli11-dev)
find_package(pugixml QUIET)
hypark_require(pugixml_FOUND "pugixml" libpugixml-dev)
find_package(nlohmann_json 3 QUIET)
hypark_require(nlohmann_json_FOUND "nlohmann-json" nlohmann-json3-dev)
# zlib's crc32: the checksum of every log record.
find_package(ZLIB QUIET)
hypark_require(ZLIB_FOUND "zlib" zlib1g-dev)
find_package(OpenSSL QUIET COMPONENTS Crypto)
hypark_require(OpenSSL_FOUND "OpenSSL (libcrypto: SHA-256 of the batch spec and of roadmap keys)" libssl-dev)
# Debian's sumo package ships libsumo without a CMake config.
find_path(LIBSUMO_INCLUDE_DIR libsumo/libsumo.h)
find_library(LIBSUMO_LIBRARY sumocpp)
if(NOT LIBSUMO_INCLUDE_DIR OR NOT LIBSUMO_LIBRARY)
  message(FATAL_ERROR "hypark: libsumo (libsumo/libsumo.h, libsumocpp.so) not found. Install the Debian package: sudo apt-get install sumo")
endif()
add_library(libsumo::libsumo UNKNOWN IMPORTED)
set_target_properties(libsumo::libsumo PROPERTIES IMPORTED_LOCATION "${LIBSUMO_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${LIBSUMO_INCLUDE_DIR}")
# The version libsumo reports, asked once here, so that the `hypark` front
# (which does not load libsumo) can write it into a plan log's header.
if(NOT HYPARK_SUMO_BUILD_VERSION_OF STREQUAL LIBSUMO_LIBRARY)
  try_run(sumo_probe_ran sumo_probe_built ${CMAKE_BINARY_DIR}/sumo_version_probe
          ${CMAKE_SOURCE_DIR}/tools/cmake/sumo_version_probe.cpp
          CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${LIBSUMO_INCLUDE_DIR}"
          LINK_LIBRARIES ${LIBSUMO_LIBRARY}
          COMPILE_OUTPUT_VARIABLE sumo_probe_compile_output
          RUN_OUTPUT_VARIABLE sumo_probe_output)
  if(NOT sumo_probe_built OR NOT sumo_probe_ran EQUAL 0 OR sumo_probe_output STREQUAL "")
    message(FATAL_ERROR "hypark: cannot ask libsumo (${LIBSUMO_LIBRARY}) for its version: ${sumo_probe_compile_output}${sumo_probe_output}")
  endif()
  set(HYPARK_SUMO_BUILD_VERSION "${sumo_probe_output}" CACHE INTERNAL "the version libsumo reports")
  set(HYPARK_SUMO_BUILD_VERSION_OF "${LIBSUMO_LIBRARY}" CACHE INTERNAL "the libsumo asked")
endif()

# ---- layers ------------------------------------------------------------------
# Each folder of src/ is one library that links only the layers below it, so a
# layer violation is a link error:
#   core        poses, segments, paths, polygons, the car; number format, version
#   collision   the car's footprint against obstacles (FCL), clearance grid
#   plan        C-PRM, path hybridization, the cost, trajectories (knows no SUMO, no protobuf)
#   problems    generated planning problems (examples, problem classes)
#   scenario    what a run is: scenario, planner settings, outcome, batch spec and row
#   io          files: TPCAP, plan requests, scenarios, batch specs, protobuf logs
#   render      SVG pictures of plans and runs, charts
#   sumo        SUMO's files (read and written) and the live bridge to libsumo
#   generate    scenario folders made from a lot layout or a TPCAP case
#   batch       many runs: runner, result CSV, report
#   cli         the `hypark` front: plan, inspect, render (no libsumo, so it starts fast)
#   sumo_commands  `hypark-sumo`: run, replay, batch, merge, and the front's commands
function(hypark_layer name)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  list(FILTER srcs EXCLUDE REGEX ".*/main\\.cpp$")
  add_library(hypark_${name} STATIC ${srcs})
  # Installed headers keep the layout of src/ under include/hypark (see
  # tools/cmake/install.cmake): a consumer writes <hypark/plan/...>, and the headers'
  # own "core/..." includes find include/hypark.
  target_include_directories(hypark_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hypark>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(hypark_${name} PUBLIC ${ARGN})
endfunction()

hypark_layer(core Eigen3::Eigen)
target_compile_definitions(hypark_core PRIVATE HYPARK_VERSION="${PROJECT_VERSION}")
hypark_layer(collision hypark_core fcl)
hypark_layer(plan hypark_collision Threads::Threads OpenSSL::Crypto)
hypark_layer(problems hypark_plan)

set(PROTO_OUT ${CMAKE_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${PROTO_OUT}/proto)
add_custom_command(
  OUTPUT ${PROTO_OUT}/proto/hypark.pb.cc ${PROTO_OUT}/proto/hypark.pb.h
  COMMAND ${Protobuf_PROTOC_EXECUTABLE} --proto_path=${CMAKE_SOURCE_DIR} --cpp_out=${PROTO_OUT}
          ${CMAKE_SOURCE_DIR}/proto/hypark.proto
  DEPENDS ${CMAKE_SOURCE_DIR}/proto/hypark.proto
  COMMENT "protoc proto/hypark.proto")
# Python bindings of the same schema, for tools/hypark_log.py (Debian's python3-protobuf).
file(MAKE_DIRECTORY ${PROTO_OUT}/python)
add_custom_command(
  OUTPUT ${PROTO_OUT}/python/proto/hypark_pb2.py
  COMMAND ${Protobuf_PROTOC_EXECUTABLE} --proto_path=${CMAKE_SOURCE_DIR} --python_out=${PROTO_OUT}/python
          ${CMAKE_SOURCE_DIR}/proto/hypark.proto
  DEPENDS ${CMAKE_SOURCE_DIR}/proto/hypark.proto
  COMMENT "protoc --python_out proto/hypark.proto")
add_custom_target(hypark_python_proto ALL DEPENDS ${PROTO_OUT}/python/proto/hypark_pb2.py)
add_library(hypark_proto STATIC ${PROTO_OUT}/proto/hypark.pb.cc)
target_include_directories(hypark_proto PUBLIC ${PROTO_OUT})
target_link_libraries(hypark_proto PUBLIC protobuf::libprotobuf)
# Generated code is not ours to warn about.
target_compile_options(hypark_proto PRIVATE -w)

hypark_layer(scenario hypark_plan)
hypark_layer(io hypark_scenario hypark_proto nlohmann_json::nlohmann_json ZLIB::ZLIB)
hypark_layer(render hypark_scenario)
hypark_layer(sumo hypark_scenario libsumo::libsumo pugixml::pugixml)
hypark_layer(generate hypark_io hypark_sumo)
hypark_layer(batch hypark_generate hypark_render OpenSSL::Crypto)
hypark_layer(cli hypark_io hypark_render hypark_problems CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(hypark_cli PRIVATE HYPARK_SUMO_BUILD_VERSION="${HYPARK_SUMO_BUILD_VERSION}")
hypark_layer(sumo_commands hypark_cli hypark_batch)
# The front finds hypark-sumo beside itself (build tree) or here, relative to
# its own folder (an install).
set(HYPARK_INSTALL_SUMO_COMMANDS_DIR ${CMAKE_INSTALL_LIBEXECDIR}/hypark)
file(RELATIVE_PATH sumo_commands_from_bin /${CMAKE_INSTALL_BINDIR} /${HYPARK_INSTALL_SUMO_COMMANDS_DIR})
set_property(SOURCE ${CMAKE_SOURCE_DIR}/src/cli/sumo_handover.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             HYPARK_SUMO_COMMANDS_DIR="${sumo_commands_from_bin}")
add_executable(hypark ${CMAKE_SOURCE_DIR}/src/cli/main.cpp)
target_link_libraries(hypark PRIVATE hypark_cli)
add_executable(hypark-sumo ${CMAKE_SOURCE_DIR}/src/sumo_commands/main.cpp)
target_link_libraries(hypark-sumo PRIVATE hypark_sumo_commands)

# ---- benchmarks and tools ----------------------------------------------------
set(HYPARK_TPCAP_DIR "${CMAKE_SOURCE_DIR}/../shared/benchmarks/tpcap" CACHE PATH
    "Folder of the public TPCAP cases (the HYPARK_TPCAP_DIR environment variable overrides it)")
# ----------------------------------------------------
file(GLOB TOOL_SRCS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/*.cpp)
# What each tool links: the layers it uses (its highest ones), not the command line.
set(tool_libraries_bench_planner hypark_io hypark_problems)
set(tool_libraries_generate_lot hypark_generate)
set(tool_libraries_tpcap_to_sumo hypark_generate)
foreach(src ${TOOL_SRCS})
  get_filename_component(tool ${src} NAME_WE)
  if(NOT DEFINED tool_libraries_${tool})
    message(FATAL_ERROR "hypark: tools/${tool}.cpp: say in CMakeLists.txt (tool_libraries_${tool}) which layers it links")
  endif()
  add_executable(${tool} ${src})
  target_link_libraries(${tool} PRIVATE ${tool_libraries_${tool}} CLI11::CLI11)
  target_compile_definitions(${tool} PRIVATE HYPARK_DEFAULT_TPCAP_DIR="${HYPARK_TPCAP_DIR}")
endforeach()

# ---- tests ---------------------------------------------------------------------
enable_testing()
include(GoogleTest)
# tests/support in pieces, each linking only what it needs, so that a test
# binary holds no more of hypark than its own layer and those below.
function(hypark_test_support name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/src)
endfunction()
# Temporary paths and scratch folders: nothing of hypark.
hypark_test_support(hypark_test_scratch_dir ${CMAKE_SOURCE_DIR}/tests/support/scratch_dir.cpp)
# The shipped scenarios' folder: a path, nothing of hypark.
add_library(hypark_test_shipped_scenarios INTERFACE)
target_include_directories(hypark_test_shipped_scenarios INTERFACE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(hypark_test_shipped_scenarios INTERFACE HYPARK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Runs the `hypark` binary as a process: needs it built, not linked.
hypark_test_support(hypark_test_command ${CMAKE_SOURCE_DIR}/tests/support/hypark_command.cpp)
target_link_libraries(hypark_test_command PUBLIC hypark_test_scratch_dir hypark_test_shipped_scenarios)
target_compile_definitions(hypark_test_command PUBLIC HYPARK_BINARY="$<TARGET_FILE:hypark>")
add_dependencies(hypark_test_command hypark hypark-sumo)
# The folder of the public TPCAP cases: a path, nothing of hypark.
hypark_test_support(hypark_test_tpcap_dir ${CMAKE_SOURCE_DIR}/tests/support/tpcap_dir.cpp)
target_compile_definitions(hypark_test_tpcap_dir PRIVATE HYPARK_DEFAULT_TPCAP_DIR="${HYPARK_TPCAP_DIR}")
# The independent path checker: geometry of its own, nothing shared with the
# planner's collision code (it links core alone, so using that code would not
# link); the tests and the OMPL benchmark judge every path with it.
hypark_test_support(hypark_path_checker ${CMAKE_SOURCE_DIR}/tests/support/path_checker.cpp)
target_link_libraries(hypark_path_checker PUBLIC hypark_core)
# The brute-force distance from a point to a world, for the distance-field and roadmap tests.
hypark_test_support(hypark_test_world_distance ${CMAKE_SOURCE_DIR}/tests/support/world_distance.cpp)
target_link_libraries(hypark_test_world_distance PUBLIC hypark_core)
# The planner settings and the validity check of the whole-maneuver tests (header only).
add_library(hypark_test_planner_runs INTERFACE)
target_link_libraries(hypark_test_planner_runs INTERFACE hypark_path_checker hypark_plan GTest::gtest)
# A small SUMO lot built with netconvert, loaded through sumo/.
hypark_test_support(hypark_test_lot_scenario ${CMAKE_SOURCE_DIR}/tests/support/lot_scenario.cpp)
target_link_libraries(hypark_test_lot_scenario PUBLIC hypark_sumo)
# Watches a batch's results file grow, read with batch/.
hypark_test_support(hypark_test_batch_rows ${CMAKE_SOURCE_DIR}/tests/support/batch_rows.cpp)
target_link_libraries(hypark_test_batch_rows PUBLIC hypark_batch)

# tests/<layer>/*_test.cpp is test_<layer>: it links hypark_<layer> (which
# brings the layers below) and the support pieces listed here, nothing else,
# so a test or a library using a higher layer fails to link. A test lives
# with the highest layer it uses. Third-party libraries a test reads its
# results with (pugixml for SVG, nlohmann-json for --json output) are listed
# here too, when its layer does not bring them.
set(test_support_collision hypark_test_world_distance)
set(test_support_plan hypark_test_planner_runs hypark_test_world_distance)
set(test_support_problems hypark_test_planner_runs)
set(test_support_io hypark_test_planner_runs hypark_test_scratch_dir hypark_test_tpcap_dir hypark_test_shipped_scenarios)
set(test_support_sumo hypark_test_lot_scenario hypark_test_scratch_dir hypark_test_shipped_scenarios)
set(test_support_render pugixml::pugixml)
set(test_support_generate hypark_test_command hypark_path_checker hypark_test_tpcap_dir hypark_test_shipped_scenarios
    nlohmann_json::nlohmann_json)
set(test_support_batch hypark_test_scratch_dir hypark_test_shipped_scenarios)
set(test_support_cli hypark_test_command hypark_test_batch_rows hypark_test_tpcap_dir hypark_test_planner_runs)
foreach(layer core collision plan problems scenario io render sumo generate batch cli)
  file(GLOB tsrcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${layer}/*_test.cpp)
  if(tsrcs)
    add_executable(test_${layer} ${tsrcs})
    target_link_libraries(test_${layer} PRIVATE hypark_${layer} ${test_support_${layer}} GTest::gtest_main)
    gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "SUMO_HOME=/usr/share/sumo")
  endif()
endforeach()
# The lot generator's tests run tools/generate_lot too.
add_dependencies(test_generate generate_lot)

# The Python log reader, run by Debian's interpreter (which has python3-protobuf).
add_test(NAME python_log_reader COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/test_hypark_log.py)
set_tests_properties(python_log_reader PROPERTIES ENVIRONMENT
  "HYPARK_BINARY=$<TARGET_FILE:hypark>;HYPARK_PROTO_PY=${PROTO_OUT}/python;PYTHONDONTWRITEBYTECODE=1")

# tools/slurm_batch.sh on a real one-node Slurm (Debian's slurm-wlm), started by the test itself.
add_test(NAME slurm_batch COMMAND /bin/bash ${CMAKE_SOURCE_DIR}/tests/slurm/slurm_batch_test.sh $<TARGET_FILE:hypark>)
set_tests_properties(slurm_batch PROPERTIES TIMEOUT 900 RESOURCE_LOCK slurm ENVIRONMENT "SUMO_HOME=/usr/share/sumo")

# libFuzzer targets (clang, -DHYPARK_FUZZ=ON) and their regression inputs, which every build runs.
include(${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz.cmake)
# The side-by-side benchmark against OMPL: built only when Debian's libompl-dev is installed.
include(${CMAKE_SOURCE_DIR}/tools/ompl_bench/ompl_bench.cmake)
# The Python module hypark (pybind11) and its tests (tests/python/*_test.py).
include(${CMAKE_SOURCE_DIR}/src/python/python_module.cmake)

# Installing (cmake --install) and the .deb (cpack -G DEB).
include(${CMAKE_SOURCE_DIR}/tools/cmake/install.cmake)
# The installed tree and the .deb (tests/package): a project outside hypark
# builds against the installed C++ package and plans; the package holds the
# binaries, the package config and its Debian dependencies.
add_test(NAME package_install_consumer COMMAND bash ${CMAKE_SOURCE_DIR}/tests/package/install_test.sh
                                               ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
add_test(NAME package_deb COMMAND bash ${CMAKE_SOURCE_DIR}/tests/package/deb_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(package_install_consumer package_deb PROPERTIES TIMEOUT 600 ENVIRONMENT "SUMO_HOME=/usr/share/sumo")
