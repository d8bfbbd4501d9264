# Validation suites (ctest label `validation`); a fast subset also runs in the default suite.
add_executable(lubdyn_pair_validation pair/test_pair_validation.cpp)
target_compile_options(lubdyn_pair_validation PRIVATE ${LUBDYN_WARNINGS})
target_link_libraries(lubdyn_pair_validation PRIVATE lubdyn_core GTest::gtest_main)
include(GoogleTest)
set(_env "OMP_THREAD_LIMIT=1;OPENBLAS_NUM_THREADS=1")
gtest_discover_tests(lubdyn_pair_validation TEST_PREFIX "validation."
  PROPERTIES LABELS validation ENVIRONMENT "${_env}")
