# A separate C project that uses an installed libtendon:
#   cmake -S libtendon/examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.20)
project(tendon_consumer LANGUAGES C)

find_package(tendon 0.1 CONFIG REQUIRED)

add_executable(velocity_polytope ../01_velocity_polytope.c)
target_link_libraries(velocity_polytope PRIVATE tendon::tendon m)
