# What `cmake --install build --prefix P` puts where, and the .deb CPack makes of it:
#   bin/hypark                       the command line (the front; no libsumo)
#   libexec/hypark/hypark-sumo       the SUMO commands, which the front execs
#   lib/libhypark_{core,collision,plan,problems}.a   the planner (static)
#   include/hypark/{core,collision,plan,problems}/   its headers, as in src/
#   lib/cmake/hypark/                find_package(hypark) -> hypark::planner
#   HYPARK_INSTALL_PYTHONDIR         the Python module, when there is one
include(CMakePackageConfigHelpers)
# cpack packages what is built (cmake --build first), and builds nothing
# itself: the package test runs it beside the other tests.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

set(HYPARK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/hypark)
# Debian's interpreter looks here (python3 -c 'import sys; print(sys.path)').
set(HYPARK_INSTALL_PYTHONDIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE PATH
    "where the hypark Python module is to be installed, relative to the prefix")

install(TARGETS hypark RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS hypark-sumo RUNTIME DESTINATION ${HYPARK_INSTALL_SUMO_COMMANDS_DIR})

# The planner layers: they know nothing of SUMO or protobuf, so another
# project links them with Eigen, FCL and threads alone. Position-independent,
# so that they can go into a shared library (a Python module) too.
set(hypark_planner_layers core collision plan problems)
foreach(layer ${hypark_planner_layers})
  set_target_properties(hypark_${layer} PROPERTIES EXPORT_NAME ${layer} POSITION_INDEPENDENT_CODE ON)
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/src/${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hypark/${layer}
          FILES_MATCHING PATTERN "*.h")
endforeach()
add_library(hypark_planner INTERFACE)
target_link_libraries(hypark_planner INTERFACE hypark_plan hypark_problems)
set_target_properties(hypark_planner PROPERTIES EXPORT_NAME planner)
add_library(hypark::planner ALIAS hypark_planner)
list(TRANSFORM hypark_planner_layers PREPEND hypark_ OUTPUT_VARIABLE hypark_planner_targets)
install(TARGETS ${hypark_planner_targets} hypark_planner EXPORT hyparkTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT hyparkTargets NAMESPACE hypark:: DESTINATION ${HYPARK_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/tools/cmake/hyparkConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/hyparkConfig.cmake INSTALL_DESTINATION ${HYPARK_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/hyparkConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/hyparkConfig.cmake ${CMAKE_BINARY_DIR}/hyparkConfigVersion.cmake
        DESTINATION ${HYPARK_INSTALL_CMAKEDIR})

# ---- the .deb: `cpack -G DEB` in the build folder ----------------------------
set(CPACK_PACKAGE_NAME hypark)
set(CPACK_PACKAGE_VENDOR "hypark")
set(CPACK_PACKAGE_CONTACT "hypark maintainers <hypark@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "parking and maneuvering planner for SUMO simulations")
set(CPACK_PACKAGE_DESCRIPTION
    "hypark plans car maneuvers (parking in and out, turning in tight lots) with C-PRM and gear-aware path hybridization, and drives them inside SUMO simulations through libsumo. It installs the hypark command line and the planner as a C++ library with a CMake package (find_package(hypark), target hypark::planner).")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The shared libraries the two executables link (libsumocpp is in `sumo`,
# libfcl in `libfcl0.7`, ...), as dpkg-shlibdeps (Debian's dpkg-dev) names them.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Debian's sumo ships libsumocpp.so without shlibs information, so
# dpkg-shlibdeps cannot name it: the package is named here, at least the
# version libsumo reported at configure time.
string(REGEX MATCH "[0-9]+\\.[0-9]+(\\.[0-9]+)?" hypark_sumo_version "${HYPARK_SUMO_BUILD_VERSION}")
set(CPACK_DEBIAN_PACKAGE_DEPENDS "sumo (>= ${hypark_sumo_version})")
# What the C++ package needs to be used (find_dependency in hyparkConfig.cmake),
# and what `hypark render --png` runs.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libeigen3-dev, libfcl-dev, libssl-dev, librsvg2-bin")
include(CPack)
