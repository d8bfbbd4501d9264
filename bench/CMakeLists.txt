# Benchmark helpers (not part of the test suite).
add_executable(lubdyn_synthetic_trajectory synthetic_trajectory.cpp)
target_include_directories(lubdyn_synthetic_trajectory PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(lubdyn_synthetic_trajectory PRIVATE hdf5::hdf5)
