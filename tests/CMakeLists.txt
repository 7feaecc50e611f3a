find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(tendon_tests
  cpp/test_structure.cpp
  cpp/test_kinematics.cpp
  cpp/test_ellipsoid.cpp
  cpp/test_polytope.cpp
  cpp/test_errors.cpp
  cpp/test_hardening.cpp
  cpp/test_map.cpp
  cpp/test_design.cpp
  cpp/test_fuzz_regress.cpp)
target_compile_features(tendon_tests PRIVATE cxx_std_17)
target_link_libraries(tendon_tests PRIVATE tendon::tendon GTest::gtest_main tendon_warnings)
gtest_discover_tests(tendon_tests DISCOVERY_TIMEOUT 30)
