add_executable(lubdyn_unit_tests
  test_lubrication.cpp
  test_pair_identities.cpp
  test_lees_edwards.cpp
  test_neighbour_list.cpp
  test_contact.cpp
  test_solvers.cpp
  test_adams_bashforth.cpp
  test_cvode.cpp
  test_config.cpp
  test_smoke_run.cpp
  test_initial_state.cpp
  test_steady_state.cpp
  test_restart.cpp
)
target_compile_options(lubdyn_unit_tests PRIVATE ${LUBDYN_WARNINGS})
target_compile_definitions(lubdyn_unit_tests PRIVATE LUBDYN_EXECUTABLE="$<TARGET_FILE:lubdyn>")
target_link_libraries(lubdyn_unit_tests PRIVATE lubdyn_core GTest::gtest_main hdf5::hdf5)
add_dependencies(lubdyn_unit_tests lubdyn)
include(GoogleTest)
# One OpenMP/OpenBLAS thread: Debian's CHOLMOD otherwise oversubscribes 2 cores (NOTES.md).
gtest_discover_tests(lubdyn_unit_tests
  PROPERTIES ENVIRONMENT "OMP_THREAD_LIMIT=1;OPENBLAS_NUM_THREADS=1")
