# FindSuiteSparse: CHOLMOD, UMFPACK and KLU from Debian's libsuitesparse-dev, which ships no CMake config.
#
# Components: CHOLMOD, UMFPACK, KLU. Defines the imported targets SuiteSparse::CHOLMOD,
# SuiteSparse::UMFPACK and SuiteSparse::KLU (each carrying its own dependencies: AMD, COLAMD, CAMD,
# CCOLAMD, BTF, SuiteSparse_config) and SuiteSparse_FOUND.

find_path(SuiteSparse_INCLUDE_DIR NAMES cholmod.h PATH_SUFFIXES suitesparse)
find_library(SuiteSparse_config_LIBRARY NAMES suitesparseconfig)

set(_ss_deps_CHOLMOD amd colamd camd ccolamd)
set(_ss_deps_UMFPACK amd)
set(_ss_deps_KLU amd colamd btf)
set(_ss_header_CHOLMOD cholmod.h)
set(_ss_header_UMFPACK umfpack.h)
set(_ss_header_KLU klu.h)

set(_ss_required SuiteSparse_INCLUDE_DIR SuiteSparse_config_LIBRARY)
foreach(_comp IN LISTS SuiteSparse_FIND_COMPONENTS)
  string(TOLOWER ${_comp} _lib)
  find_library(SuiteSparse_${_comp}_LIBRARY NAMES ${_lib})
  set(_deps_found TRUE)
  set(_dep_libs "")
  foreach(_dep IN LISTS _ss_deps_${_comp})
    find_library(SuiteSparse_${_dep}_LIBRARY NAMES ${_dep})
    if(SuiteSparse_${_dep}_LIBRARY)
      list(APPEND _dep_libs ${SuiteSparse_${_dep}_LIBRARY})
    else()
      set(_deps_found FALSE)
    endif()
  endforeach()
  if(SuiteSparse_${_comp}_LIBRARY AND _deps_found AND SuiteSparse_INCLUDE_DIR
     AND EXISTS "${SuiteSparse_INCLUDE_DIR}/${_ss_header_${_comp}}")
    set(SuiteSparse_${_comp}_FOUND TRUE)
    if(NOT TARGET SuiteSparse::${_comp})
      add_library(SuiteSparse::${_comp} UNKNOWN IMPORTED)
      set_target_properties(SuiteSparse::${_comp} PROPERTIES
        IMPORTED_LOCATION "${SuiteSparse_${_comp}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES "${_dep_libs};${SuiteSparse_config_LIBRARY}")
    endif()
  else()
    set(SuiteSparse_${_comp}_FOUND FALSE)
  endif()
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparse REQUIRED_VARS ${_ss_required} HANDLE_COMPONENTS)
mark_as_advanced(SuiteSparse_INCLUDE_DIR SuiteSparse_config_LIBRARY)
