cmake_minimum_required(VERSION 3.20)
project(libtendon VERSION 0.1.0 LANGUAGES C CXX)

# A plain configure builds and installs the library only; the Makefile (make
# test, make bench) turns the test suite and the benchmarks on, so a user's
# install build needs neither GoogleTest nor the time to compile them.
option(TENDON_BUILD_TESTS "Build the GoogleTest suite and the C example" OFF)
option(TENDON_BUILD_BENCHMARKS "Build the benchmarks" OFF)
option(TENDON_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(TENDON_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
option(TENDON_SCALAR_LANES "Maps one configuration at a time, as on a target without SSE2 (make test-asan)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(tendon_warnings INTERFACE)
target_compile_options(tendon_warnings INTERFACE -Wall -Wextra -Wpedantic)

configure_file(libtendon/src/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.h @ONLY)

add_library(tendon SHARED
  libtendon/src/common.cpp
  libtendon/src/rank.cpp
  libtendon/src/inputs.cpp
  libtendon/src/hpolytope.cpp
  libtendon/src/build_info.cpp
  libtendon/src/structure.cpp
  libtendon/src/kinematics.cpp
  libtendon/src/ellipsoid.cpp
  libtendon/src/box_polytope.cpp
  libtendon/src/point_hull.cpp
  libtendon/src/polytope.cpp
  libtendon/src/support.cpp
  libtendon/src/hull.cpp
  libtendon/src/triangle_hull.cpp
  libtendon/src/zonotope.cpp
  libtendon/src/force_slice.cpp
  libtendon/src/tensions.cpp
  libtendon/src/force.cpp
  libtendon/src/redundant.cpp
  libtendon/src/workspace.cpp
  libtendon/src/posture_map.cpp
  libtendon/src/routing.cpp
  libtendon/src/isotropic.cpp
  libtendon/src/optimize.cpp
)
add_library(tendon::tendon ALIAS tendon)
target_compile_features(tendon PRIVATE cxx_std_17)
target_include_directories(tendon
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/libtendon/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated libtendon/src)
find_package(Threads REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# qhull's reentrant library (Debian libqhull-dev): the hulls of many points.
find_path(QHULL_R_INCLUDE_DIR libqhull_r/libqhull_r.h REQUIRED)
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)
target_include_directories(tendon PRIVATE ${QHULL_R_INCLUDE_DIR})
target_link_libraries(tendon PRIVATE Eigen3::Eigen tendon_warnings Threads::Threads NLopt::nlopt
                                     PkgConfig::IPOPT ${QHULL_R_LIBRARY})
target_compile_definitions(tendon PRIVATE BUILDING_TENDON PUBLIC TENDON_SHARED)
set_target_properties(tendon PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# libtendon never reads errno: sqrt and friends may then be inlined.
target_compile_options(tendon PRIVATE -fno-math-errno)
if(NOT SKBUILD)
  set_target_properties(tendon PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
endif()

if(TENDON_SCALAR_LANES)
  target_compile_definitions(tendon PRIVATE TENDON_SCALAR_LANES)
endif()

if(TENDON_SANITIZE)
  target_compile_options(tendon PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(tendon PUBLIC -fsanitize=address,undefined)
endif()

if(TENDON_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TENDON_BUILD_FUZZERS needs clang (CC=clang CXX=clang++)")
  endif()
  # The library gets coverage instrumentation and the sanitizers; the fuzz
  # targets add libFuzzer's main.
  target_compile_options(tendon PUBLIC -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  target_link_options(tendon PUBLIC -fsanitize=address,undefined)
endif()

if(SKBUILD)
  # Wheel: the shared library sits inside the Python package, found by ctypes.
  install(TARGETS tendon LIBRARY DESTINATION tendon)
else()
  # An installed package for C and C++ consumers: find_package(tendon CONFIG)
  # gives the imported target tendon::tendon, pkg-config gives tendon.pc.
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  # A directory of tendon.pc: ${prefix}/DIR for a relative DIR (the usual
  # case), DIR itself when the caller gave an absolute one.
  function(tendon_pc_dir out dir)
    if(IS_ABSOLUTE "${dir}")
      set(${out} "${dir}" PARENT_SCOPE)
    else()
      set(${out} "\${prefix}/${dir}" PARENT_SCOPE)
    endif()
  endfunction()
  set(_tendon_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/tendon)
  install(TARGETS tendon EXPORT tendonTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY libtendon/include/tendon DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT tendonTargets NAMESPACE tendon:: DESTINATION ${_tendon_cmake_dir})
  configure_package_config_file(libtendon/cmake/tendonConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/tendonConfig.cmake INSTALL_DESTINATION ${_tendon_cmake_dir})
  # 0.x: a minor release may change the API, so only the same minor version is compatible.
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tendonConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tendonConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/tendonConfigVersion.cmake DESTINATION ${_tendon_cmake_dir})
  # tendon.pc finds its prefix from its own place (${pcfiledir}): the install
  # prefix is only known at `cmake --install --prefix` time.
  tendon_pc_dir(TENDON_PC_LIBDIR ${CMAKE_INSTALL_LIBDIR})
  tendon_pc_dir(TENDON_PC_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR})
  file(RELATIVE_PATH TENDON_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
  configure_file(libtendon/cmake/tendon.pc.in ${CMAKE_CURRENT_BINARY_DIR}/tendon.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tendon.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()

if(TENDON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(TENDON_BUILD_TESTS)
  # The C example, run as a smoke test (its Python twin runs under pytest).
  add_executable(example_01_velocity_polytope libtendon/examples/01_velocity_polytope.c)
  target_link_libraries(example_01_velocity_polytope PRIVATE tendon::tendon m)
  add_test(NAME example_01_velocity_polytope COMMAND example_01_velocity_polytope)
  set_tests_properties(example_01_velocity_polytope PROPERTIES
    PASS_REGULAR_EXPRESSION "12 vertices, 8 facets, v_a = 7.698004, v_max = 16.329932")
endif()

if(TENDON_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()

if(TENDON_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
