add_executable(bench_polytope bench_polytope.cpp)
target_compile_features(bench_polytope PRIVATE cxx_std_17)
target_link_libraries(bench_polytope PRIVATE tendon::tendon)

# Workspace-map throughput against a hand-written loop (make bench-map).
add_executable(bench_map bench_map.cpp)
target_compile_features(bench_map PRIVATE cxx_std_17)
target_link_libraries(bench_map PRIVATE tendon::tendon tendon_warnings)

# Hand-written kernels against CLP, GLPK, qhull and Eigen (make bench-kernels):
# built only where CLP and GLPK are installed (TENDON_SETUP_BENCH=1 setup.sh
# installs them; the library, its tests and CI do not use them). It links the
# library's own objects, to reach SupportOracle, point_hull and small_lu.hpp.
pkg_check_modules(CLP IMPORTED_TARGET clp)
find_path(GLPK_INCLUDE_DIR glpk.h)
find_library(GLPK_LIBRARY glpk)
if(CLP_FOUND AND GLPK_INCLUDE_DIR AND GLPK_LIBRARY)
  add_executable(bench_kernels bench_kernels.cpp $<TARGET_OBJECTS:tendon>)
  target_compile_features(bench_kernels PRIVATE cxx_std_17)
  target_include_directories(bench_kernels PRIVATE ${PROJECT_SOURCE_DIR}/libtendon/src
                             ${PROJECT_SOURCE_DIR}/libtendon/include ${GLPK_INCLUDE_DIR})
  target_compile_definitions(bench_kernels PRIVATE TENDON_SHARED BUILDING_TENDON)
  target_link_libraries(bench_kernels PRIVATE Eigen3::Eigen PkgConfig::CLP ${GLPK_LIBRARY} Threads::Threads
                        NLopt::nlopt PkgConfig::IPOPT ${QHULL_R_LIBRARY})
endif()
