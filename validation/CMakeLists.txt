# Validation suites (ctest label `validation`); a fast subset also runs in the default suite.
include(GoogleTest)
set(_env "OMP_THREAD_LIMIT=1;OPENBLAS_NUM_THREADS=1")

function(lubdyn_validation target)
  add_executable(${target} ${ARGN})
  target_compile_options(${target} PRIVATE ${LUBDYN_WARNINGS})
  target_compile_definitions(${target} PRIVATE LUBDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${target} PRIVATE lubdyn_core GTest::gtest_main hdf5::hdf5)
  gtest_discover_tests(${target} TEST_PREFIX "validation."
    PROPERTIES LABELS validation ENVIRONMENT "${_env}")
endfunction()

lubdyn_validation(lubdyn_pair_validation pair/test_pair_validation.cpp pair/test_unequal_pair_validation.cpp)
lubdyn_validation(lubdyn_adaptive_validation adaptive/test_pair_convergence.cpp adaptive/test_many_body.cpp)

# Fast subset in the default suite: the claims that take about a second each.
add_test(NAME pair_validation_fast
  COMMAND lubdyn_pair_validation
    --gtest_filter=PairValidation.A_*:PairValidation.C_*:PairValidation.G_*:PairValidation.E_*:UnequalPairValidation.Planar*:UnequalPairValidation.Exchanging*)
set_tests_properties(pair_validation_fast PROPERTIES ENVIRONMENT "${_env}")
