add_executable(lubdyn_unit_tests
  test_lubrication.cpp
  test_polydisperse_lubrication.cpp
  test_polydisperse_model.cpp
  test_bidisperse_run.cpp
  test_stress.cpp
  test_pair_identities.cpp
  test_lees_edwards.cpp
  test_neighbour_list.cpp
  test_contact.cpp
  test_solvers.cpp
  test_subdomains.cpp
  test_block_solve.cpp
  test_adams_bashforth.cpp
  test_cutoff_switch.cpp
  test_cvode.cpp
  test_config.cpp
  test_smoke_run.cpp
  test_initial_state.cpp
  test_particle_radii.cpp
  test_steady_state.cpp
  test_restart.cpp
  test_shear_reversal.cpp
  test_analysis.cpp
  test_campaign.cpp
  test_reliability.cpp
)
target_compile_options(lubdyn_unit_tests PRIVATE ${LUBDYN_WARNINGS})
target_precompile_headers(lubdyn_unit_tests PRIVATE <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Core> <Eigen/Geometry> <vector> <string>)
target_compile_definitions(lubdyn_unit_tests PRIVATE LUBDYN_EXECUTABLE="$<TARGET_FILE:lubdyn>"
  LUBDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(lubdyn_unit_tests PRIVATE lubdyn_core GTest::gtest_main hdf5::hdf5 SuiteSparse::cholmod)
# test_subdomains.cpp checks a back-end's private preconditioner class directly.
target_include_directories(lubdyn_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
add_dependencies(lubdyn_unit_tests lubdyn)
include(GoogleTest)
# One OpenMP/OpenBLAS thread: Debian's CHOLMOD otherwise oversubscribes 2 cores (docs/building.md).
# Not through gtest_discover_tests(PROPERTIES ENVIRONMENT "A;B"): its PROPERTIES are a list, so
# only A arrived. A file ctest reads after the discovered tests sets both on every one of them.
gtest_discover_tests(lubdyn_unit_tests TEST_LIST lubdyn_unit_tests_TESTS)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/unit_test_environment.cmake
  "set_tests_properties(\${lubdyn_unit_tests_TESTS} PROPERTIES ENVIRONMENT \"OMP_THREAD_LIMIT=1;OPENBLAS_NUM_THREADS=1\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/unit_test_environment.cmake)

# The trajectory opens in h5py and MDAnalysis (Debian's /usr/bin/python3 packages).
add_test(NAME h5md_readers
  COMMAND bash -c "set -e; d=$(mktemp -d); \
printf '%s' '{\"particles\": {\"count\": 30, \"box_length\": 8.0}, \"contact\": {\"roughness\": 0.002, \"friction\": 0.5}, \"run\": {\"strain\": 0.032, \"sample_interval\": 0.008}, \"output\": {\"dir\": \"'$d/out'\"}}' > $d/c.json; \
$<TARGET_FILE:lubdyn> run --quiet $d/c.json; \
/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_h5md_readers.py $d/out/trajectory.h5 30 5; rm -rf $d")
set_tests_properties(h5md_readers PROPERTIES ENVIRONMENT "OMP_THREAD_LIMIT=1;OPENBLAS_NUM_THREADS=1")

# Every committed config validates (lubdyn run/pair --check).
file(GLOB _run_configs ${PROJECT_SOURCE_DIR}/configs/*.json ${PROJECT_SOURCE_DIR}/configs/paper/*.json
     ${PROJECT_SOURCE_DIR}/bench/configs/*.json ${PROJECT_SOURCE_DIR}/validation/adaptive/make_initial_state.json
     ${PROJECT_SOURCE_DIR}/validation/steady_state/*.json)
list(FILTER _run_configs EXCLUDE REGEX "results\\.json$")  # measured figures, not configs
foreach(_c IN LISTS _run_configs)
  file(RELATIVE_PATH _name ${PROJECT_SOURCE_DIR} ${_c})
  add_test(NAME "config_check:${_name}" COMMAND lubdyn run --check ${_c} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
# Every committed campaign expands into run configs that validate (campaign expand --dry-run
# checks each expanded run and writes nothing).
file(GLOB _campaigns ${PROJECT_SOURCE_DIR}/configs/campaigns/*.json
     ${PROJECT_SOURCE_DIR}/validation/paper/layering/campaign.json
     ${PROJECT_SOURCE_DIR}/validation/paper/layering/start_campaign.json
     ${PROJECT_SOURCE_DIR}/validation/rheology/steady_campaign.json)
foreach(_c IN LISTS _campaigns)
  file(RELATIVE_PATH _name ${PROJECT_SOURCE_DIR} ${_c})
  add_test(NAME "campaign_check:${_name}" COMMAND lubdyn campaign expand --dry-run ${_c} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
file(GLOB _pair_configs ${PROJECT_SOURCE_DIR}/validation/pair/configs/*.json)
foreach(_c IN LISTS _pair_configs)
  file(RELATIVE_PATH _name ${PROJECT_SOURCE_DIR} ${_c})
  add_test(NAME "config_check:${_name}" COMMAND lubdyn pair --check ${_c})
endforeach()
