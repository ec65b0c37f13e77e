# ---- the Python module (src/python, tools/hypark) ----------------------------
# hypark._hypark, built with Debian's pybind11 for Debian's /usr/bin/python3
# (not a pyenv or venv interpreter on PATH: the tests and the TraCI example run
# with Debian's python3-numpy, python3-pandas, python3-protobuf and SUMO's traci).
# It links the layers `hypark plan` uses below the command line, nothing of SUMO.
# Not in a sanitizer build (tools/test.sh --sanitize, tools/fuzz.sh): Debian's
# python3 is not instrumented, so it cannot load a module that is; the normal
# build (the first step of .ci/run) builds and tests it.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  message(STATUS "hypark: the Python module is not built with sanitizers (python3 is not instrumented)")
  return()
endif()
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the hypark module is built for")
find_package(Python3 COMPONENTS Interpreter Development QUIET)
hypark_require(Python3_Development_FOUND "Python 3 headers" python3-dev)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
hypark_require(pybind11_FOUND "pybind11" pybind11-dev)

# A shared module holds only position-independent code.
foreach(lib hypark_core hypark_collision hypark_plan hypark_problems hypark_scenario hypark_io hypark_proto)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()

file(GLOB HYPARK_PYTHON_SRCS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/python/*.cpp)
# NO_EXTRAS: no link-time optimisation (the layers are not built for it; it only makes the link slow).
pybind11_add_module(hypark_python MODULE NO_EXTRAS ${HYPARK_PYTHON_SRCS})
set_target_properties(hypark_python PROPERTIES OUTPUT_NAME _hypark
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(hypark_python PRIVATE hypark_io hypark_problems)
# tools/hypark finds the module in build/python (or $HYPARK_PYTHON_MODULE_DIR).
set(HYPARK_PYTHON_MODULE_DIR ${CMAKE_BINARY_DIR}/python)

# Tests of tests/python/*_test.py, each a ctest of its own, run by Debian's interpreter.
set(HYPARK_PYTHON_TEST_ENV
    "HYPARK_BINARY=$<TARGET_FILE:hypark>;HYPARK_PROTO_PY=${PROTO_OUT}/python;HYPARK_PYTHON_MODULE_DIR=${HYPARK_PYTHON_MODULE_DIR};HYPARK_TPCAP_DIR=${HYPARK_TPCAP_DIR};HYPARK_BUILD_DIR=${CMAKE_BINARY_DIR};SUMO_HOME=/usr/share/sumo;PYTHONDONTWRITEBYTECODE=1")
file(GLOB HYPARK_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/python/*_test.py)
foreach(test ${HYPARK_PYTHON_TESTS})
  get_filename_component(name ${test} NAME_WE)
  string(REGEX REPLACE "_test$" "" name ${name})
  add_test(NAME python_${name} COMMAND /usr/bin/python3 ${test})
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${HYPARK_PYTHON_TEST_ENV}" TIMEOUT 600)
endforeach()
