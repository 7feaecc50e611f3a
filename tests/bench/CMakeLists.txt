add_executable(bench_polytope bench_polytope.cpp)
target_compile_features(bench_polytope PRIVATE cxx_std_17)
target_link_libraries(bench_polytope PRIVATE tendon::tendon)

# Workspace-map throughput against a hand-written loop (make bench-map).
add_executable(bench_map bench_map.cpp)
target_compile_features(bench_map PRIVATE cxx_std_17)
target_link_libraries(bench_map PRIVATE tendon::tendon tendon_warnings)
