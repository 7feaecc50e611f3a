find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(tendon_tests
  cpp/test_structure.cpp
  cpp/test_kinematics.cpp
  cpp/test_ellipsoid.cpp
  cpp/test_polytope.cpp
  cpp/test_force.cpp
  cpp/test_force_map.cpp
  cpp/test_errors.cpp
  cpp/test_hardening.cpp
  cpp/test_map.cpp
  cpp/test_posture_map.cpp
  cpp/test_redundant.cpp
  cpp/test_support.cpp
  cpp/test_optimize.cpp
  cpp/test_fuzz_regress.cpp)
target_compile_features(tendon_tests PRIVATE cxx_std_17)

# The paper's numbers: one reference file for the C++ tests, pytest and the
# reports. paper_data.hpp is generated from it at configure time.
set(_paper_json ${PROJECT_SOURCE_DIR}/reports/reference/paper_examples.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_paper_json})
file(READ ${_paper_json} _paper)
# Flattens the JSON number or (nested) array at the path ARGN, row-major, into
# a C initializer list in ${out}.
function(_paper_values out)
  string(JSON _type TYPE "${_paper}" ${ARGN})
  if(NOT _type STREQUAL "ARRAY")
    string(JSON _v GET "${_paper}" ${ARGN})
    set(${out} "${_v}" PARENT_SCOPE)
    return()
  endif()
  string(JSON _len LENGTH "${_paper}" ${ARGN})
  math(EXPR _last "${_len} - 1")
  set(_items "")
  foreach(_i RANGE ${_last})
    _paper_values(_item ${ARGN} ${_i})
    list(APPEND _items "${_item}")
  endforeach()
  list(JOIN _items ", " _joined)
  set(${out} "${_joined}" PARENT_SCOPE)
endfunction()
_paper_values(PAPER_EX1_LENGTHS example1 link_lengths_value)
_paper_values(PAPER_EX1_Q example1 configuration_deg)
_paper_values(PAPER_A_K1 example1 A_k1 value)
_paper_values(PAPER_A_K2 example1 A_k2 value)
_paper_values(PAPER_EX2_LENGTHS example2 link_lengths_value)
_paper_values(PAPER_EX2_Q example2 configuration_deg)
_paper_values(PAPER_A_K example2 A_k value)
_paper_values(PAPER_EX2_SMAX example2 tendon_speed_limits)
string(JSON _n LENGTH "${_paper}" example2 printed_vertices_p1_to_p12)
math(EXPR _last "${_n} - 1")
set(PAPER_PRINTED "")
foreach(_i RANGE ${_last})
  _paper_values(_row example2 printed_vertices_p1_to_p12 ${_i})
  list(APPEND PAPER_PRINTED "{${_row}}")
endforeach()
list(JOIN PAPER_PRINTED ", " PAPER_PRINTED)
_paper_values(PAPER_PRINTED_VA example2 printed_v_a)
_paper_values(PAPER_PRINTED_VMAX example2 printed_v_max)
configure_file(cpp/paper_data.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_data.hpp @ONLY)
target_include_directories(tendon_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated
                           ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(tendon_tests PRIVATE tendon::tendon GTest::gtest_main tendon_warnings)
gtest_discover_tests(tendon_tests DISCOVERY_TIMEOUT 30)
