# Fuzz targets: tests/fuzz/<name>_fuzz.cpp, each defining LLVMFuzzerTestOneInput.
#
# -DHYPARK_FUZZ=ON (clang only; tools/fuzz.sh configures build-fuzz/ so):
#   fuzz_<name> is a libFuzzer binary (-fsanitize=fuzzer). The hypark
#   libraries it links are instrumented by the CMAKE_CXX_FLAGS the script sets
#   (-fsanitize=fuzzer-no-link,address,undefined); build only the fuzz_*
#   targets, SUMO and the app are not needed.
# Every other build (gcc, no libFuzzer):
#   fuzz_<name>_replay is the same target with tests/fuzz/replay_main.cpp as
#   its main, and ctest runs it as fuzz_<name> over the seed corpus
#   tests/fuzz/corpus/<name>/ and the inputs that once crashed it,
#   tests/fuzz/regressions/<name>/.

option(HYPARK_FUZZ "Build the libFuzzer targets (clang only)" OFF)

set(HYPARK_FUZZ_DIR ${CMAKE_SOURCE_DIR}/tests/fuzz)
# name -> the hypark library it needs
set(HYPARK_FUZZ_TARGETS
    log hypark_io
    tpcap hypark_io
    scenario hypark_io
    batch_spec hypark_io
    lot_outcome_json hypark_io
    local_planner hypark_plan
    escape_maneuver hypark_plan)

if(HYPARK_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "hypark: HYPARK_FUZZ needs clang (libFuzzer); configure with CXX=clang++")
endif()

set(fuzz_names "")
list(LENGTH HYPARK_FUZZ_TARGETS fuzz_n)
math(EXPR fuzz_last "${fuzz_n} - 1")
foreach(i RANGE 0 ${fuzz_last} 2)
  math(EXPR j "${i} + 1")
  list(GET HYPARK_FUZZ_TARGETS ${i} name)
  list(GET HYPARK_FUZZ_TARGETS ${j} library)
  list(APPEND fuzz_names ${name})
  set(src ${HYPARK_FUZZ_DIR}/${name}_fuzz.cpp)
  if(HYPARK_FUZZ)
    add_executable(fuzz_${name} ${src})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set(target fuzz_${name})
  else()
    add_executable(fuzz_${name}_replay ${src} ${HYPARK_FUZZ_DIR}/replay_main.cpp)
    set(target fuzz_${name}_replay)
    set(inputs ${HYPARK_FUZZ_DIR}/corpus/${name})
    # Re-configure when a regression input is added, so its folder is passed.
    file(GLOB regressions CONFIGURE_DEPENDS ${HYPARK_FUZZ_DIR}/regressions/${name}/*)
    if(regressions)
      list(APPEND inputs ${HYPARK_FUZZ_DIR}/regressions/${name})
    endif()
    add_test(NAME fuzz_${name} COMMAND ${target} ${inputs})
    set_tests_properties(fuzz_${name} PROPERTIES TIMEOUT 300)
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(${target} PRIVATE ${library})
endforeach()

if(HYPARK_FUZZ)
  # One target to build them all: tools/fuzz.sh builds this, not `all`.
  list(TRANSFORM fuzz_names PREPEND fuzz_ OUTPUT_VARIABLE fuzz_binaries)
  add_custom_target(hypark_fuzzers DEPENDS ${fuzz_binaries})
endif()
