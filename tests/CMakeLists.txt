add_executable(lubdyn_unit_tests
  test_lubrication.cpp
  test_pair_identities.cpp
)
target_compile_options(lubdyn_unit_tests PRIVATE ${LUBDYN_WARNINGS})
target_link_libraries(lubdyn_unit_tests PRIVATE lubdyn_core GTest::gtest_main)
include(GoogleTest)
# One OpenMP/OpenBLAS thread: Debian's CHOLMOD otherwise oversubscribes 2 cores (NOTES.md).
gtest_discover_tests(lubdyn_unit_tests PROPERTIES ENVIRONMENT "OMP_THREAD_LIMIT=1;OPENBLAS_NUM_THREADS=1")
