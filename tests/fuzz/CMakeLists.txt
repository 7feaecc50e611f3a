# libFuzzer targets (clang only): one per entry-point family of the C API.
# Configure a separate tree:  CC=clang CXX=clang++ cmake -S . -B build-fuzz -DTENDON_BUILD_FUZZERS=ON
# A new family is one file plus one line here.
set(TENDON_FUZZ_TARGETS structure kinematics ellipsoid polytope force map design posture_map)
foreach(t IN LISTS TENDON_FUZZ_TARGETS)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_compile_features(fuzz_${t} PRIVATE cxx_std_17)
  target_include_directories(fuzz_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
  target_link_libraries(fuzz_${t} PRIVATE tendon::tendon tendon_warnings)
  target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
