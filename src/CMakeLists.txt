configure_file(${PROJECT_SOURCE_DIR}/include/lubdyn/version.hpp.in
               ${PROJECT_BINARY_DIR}/generated/lubdyn/version.hpp @ONLY)
# The revision is looked up at every build, not at configure time, so that a binary built after
# a commit names that commit (summary.json's lubdyn_revision).
set(LUBDYN_REVISION_CPP ${PROJECT_BINARY_DIR}/generated/revision.cpp)
add_custom_target(lubdyn_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DIN=${PROJECT_SOURCE_DIR}/src/revision.cpp.in
          -DOUT=${LUBDYN_REVISION_CPP} -P ${PROJECT_SOURCE_DIR}/cmake/write_revision.cmake
  BYPRODUCTS ${LUBDYN_REVISION_CPP}
  COMMENT "lubdyn source revision"
  VERBATIM)

# One library per layer would be overkill at this size; one core library whose sources are
# grouped by layer (see ARCHITECTURE.md), and the CLI on top.
add_library(lubdyn_core
  geometry/neighbour_list.cpp
  geometry/spatial_order.cpp
  physics/lubrication.cpp
  physics/polydisperse_lubrication.cpp
  physics/contact.cpp
  physics/stress.cpp
  mobility/resistance_matrix.cpp
  mobility/cholmod_solver.cpp
  mobility/klu_solver.cpp
  mobility/cg_solver.cpp
  mobility/near_contact_preconditioner.cpp
  mobility/block_triangular_solve.cpp
  mobility/subdomain_partition.cpp
  mobility/mobility_solver.cpp
  mobility/threading.cpp
  model/contact_bookkeeping.cpp
  model/cutoff_switch.cpp
  model/particle_stress.cpp
  model/suspension_model.cpp
  integrators/adams_bashforth4.cpp
  integrators/cvode_adams.cpp
  io/config_reader.cpp
  io/run_config.cpp
  io/config_defaults.cpp
  io/run_checkpoint_meta.cpp
  io/output_files.cpp
  io/h5md_writer.cpp
  io/checkpoint.cpp
  io/h5md_reader.cpp
  io/campaign.cpp
  io/campaign_reuse.cpp
  analysis/diffusion.cpp
  analysis/trajectory_analysis.cpp
  analysis/analysis_report.cpp
  analysis/campaign_table.cpp
  simulation/initial_state.cpp
  simulation/particle_radii.cpp
  simulation/progress.cpp
  simulation/steady_state.cpp
  simulation/integrator_factory.cpp
  simulation/run_driver.cpp
  simulation/run_summary.cpp
  simulation/fault_injection.cpp
  simulation/pair_driver.cpp
  ${LUBDYN_REVISION_CPP}
)
add_dependencies(lubdyn_core lubdyn_revision)
target_include_directories(lubdyn_core PUBLIC
  ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/generated)
target_compile_options(lubdyn_core PRIVATE ${LUBDYN_WARNINGS})
# The heavy headers most sources include, compiled once (the build's largest cost on 2 cores).
target_precompile_headers(lubdyn_core PRIVATE <nlohmann/json.hpp> <Eigen/Core> <Eigen/Geometry> <vector> <string>)
if(LUBDYN_TRACE_CG)
  target_compile_definitions(lubdyn_core PRIVATE LUBDYN_TRACE_CG=1)
endif()
target_link_libraries(lubdyn_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json SUNDIALS::cvode SUNDIALS::nvecserial
         SUNDIALS::sunnonlinsolfixedpoint
  PRIVATE SuiteSparse::cholmod SuiteSparse::klu hdf5::hdf5 OpenMP::OpenMP_CXX ${OPENBLAS_LIBRARY})

add_executable(lubdyn cli/main.cpp cli/run_command.cpp cli/pair_command.cpp cli/analyze_command.cpp cli/campaign_command.cpp
  cli/thread_environment.cpp)
target_compile_definitions(lubdyn PRIVATE LUBDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(lubdyn PRIVATE ${LUBDYN_WARNINGS})
target_link_libraries(lubdyn PRIVATE lubdyn_core CLI11::CLI11 OpenMP::OpenMP_CXX)
