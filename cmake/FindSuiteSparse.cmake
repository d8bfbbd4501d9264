# Find module for SuiteSparse 5.x (Debian 12 ships neither a CMake config nor pkg-config files).
# Provides imported targets SuiteSparse::cholmod and SuiteSparse::klu with their dependencies.
find_path(SuiteSparse_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)

set(_ss_components cholmod klu btf amd colamd camd ccolamd suitesparseconfig)
foreach(_c IN LISTS _ss_components)
  find_library(SuiteSparse_${_c}_LIBRARY NAMES ${_c})
  list(APPEND _ss_required SuiteSparse_${_c}_LIBRARY)
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparse REQUIRED_VARS SuiteSparse_INCLUDE_DIR ${_ss_required})

if(SuiteSparse_FOUND)
  foreach(_c IN LISTS _ss_components)
    if(NOT TARGET SuiteSparse::${_c})
      add_library(SuiteSparse::${_c} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${_c} PROPERTIES
        IMPORTED_LOCATION "${SuiteSparse_${_c}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
    endif()
  endforeach()
  set_property(TARGET SuiteSparse::amd APPEND PROPERTY INTERFACE_LINK_LIBRARIES SuiteSparse::suitesparseconfig)
  set_property(TARGET SuiteSparse::colamd APPEND PROPERTY INTERFACE_LINK_LIBRARIES SuiteSparse::suitesparseconfig)
  set_property(TARGET SuiteSparse::btf APPEND PROPERTY INTERFACE_LINK_LIBRARIES SuiteSparse::suitesparseconfig)
  set_property(TARGET SuiteSparse::cholmod APPEND PROPERTY INTERFACE_LINK_LIBRARIES
    SuiteSparse::amd SuiteSparse::colamd SuiteSparse::camd SuiteSparse::ccolamd SuiteSparse::suitesparseconfig)
  set_property(TARGET SuiteSparse::klu APPEND PROPERTY INTERFACE_LINK_LIBRARIES
    SuiteSparse::btf SuiteSparse::amd SuiteSparse::colamd SuiteSparse::suitesparseconfig)
endif()
mark_as_advanced(SuiteSparse_INCLUDE_DIR)
