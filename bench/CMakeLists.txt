# Benchmark helpers (not part of the test suite).
add_executable(lubdyn_synthetic_trajectory synthetic_trajectory.cpp)
target_include_directories(lubdyn_synthetic_trajectory PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(lubdyn_synthetic_trajectory PRIVATE hdf5::hdf5)

# Google Benchmark suite (Debian libbenchmark-dev): the pieces of one time step.
find_package(benchmark REQUIRED)
add_executable(lubdyn_benchmarks lubdyn_benchmarks.cpp)
target_link_libraries(lubdyn_benchmarks PRIVATE lubdyn_core benchmark::benchmark SuiteSparse::cholmod)
# The near-contact preconditioner's header is private to src/mobility (as for the tests).
target_include_directories(lubdyn_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(lubdyn_benchmarks PRIVATE LUBDYN_BENCH_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# What two threads can gain on the machine at hand (barrier, cache-line round trip, shared units).
add_executable(lubdyn_thread_probe thread_probe.cpp)
target_link_libraries(lubdyn_thread_probe PRIVATE benchmark::benchmark OpenMP::OpenMP_CXX)
target_include_directories(lubdyn_thread_probe PRIVATE ${PROJECT_SOURCE_DIR}/src)  # mobility/team_barrier.hpp
