# Defines the imported target sphexlo::lammps (headers, and the library where one
# should be linked) plus MPI, from whichever LAMMPS the user points at, and
#   SPHEXLO_LAMMPS_VERSION_ID  the version of that LAMMPS as a YYYYMMDD number
#   SPHEXLO_LAMMPS_VERSION     the same as LAMMPS writes it ("4 Feb 2025")
# It stops with an error when that version is older than SPHEXLO_MIN_LAMMPS.

add_library(sphexlo::lammps INTERFACE IMPORTED)

# LAMMPS versions are release dates: "#define LAMMPS_VERSION "4 Feb 2025"" in version.h,
# and 20250204 or 2025.2.4 in LAMMPSConfigVersion.cmake (what find_package(LAMMPS) sets
# as LAMMPS_VERSION).
set(_sphexlo_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)

function(_sphexlo_version_from_header header out)
  file(STRINGS "${header}" _line REGEX "#define LAMMPS_VERSION ")
  if(NOT _line MATCHES "\"([0-9]+) ([A-Za-z]+) ([0-9]+)\"")
    message(FATAL_ERROR "SPH-EXLO: cannot read the LAMMPS version from ${header}")
  endif()
  list(FIND _sphexlo_months "${CMAKE_MATCH_2}" _month)
  if(_month LESS 0)
    message(FATAL_ERROR "SPH-EXLO: no month '${CMAKE_MATCH_2}' in the version of ${header}")
  endif()
  math(EXPR _id "${CMAKE_MATCH_3} * 10000 + (${_month} + 1) * 100 + ${CMAKE_MATCH_1}")
  set(${out} "${_id}" PARENT_SCOPE)
endfunction()

# a CMake package version: 20250204 up to the 4 Feb 2025 release, 2025.7.22.4 (year,
# month, day, update) since 22 Jul 2025
function(_sphexlo_version_id version out)
  if(version MATCHES "^([0-9][0-9][0-9][0-9])\\.([0-9]+)\\.([0-9]+)")
    math(EXPR _id "${CMAKE_MATCH_1} * 10000 + ${CMAKE_MATCH_2} * 100 + ${CMAKE_MATCH_3}")
    set(${out} "${_id}" PARENT_SCOPE)
  else()
    set(${out} "${version}" PARENT_SCOPE)
  endif()
endfunction()

function(_sphexlo_version_from_config_version file out)
  file(STRINGS "${file}" _line REGEX "set\\(PACKAGE_VERSION ")
  if(NOT _line MATCHES "\"([0-9.]+)\"")
    message(FATAL_ERROR "SPH-EXLO: cannot read the LAMMPS version from ${file}")
  endif()
  _sphexlo_version_id("${CMAKE_MATCH_1}" _id)
  set(${out} "${_id}" PARENT_SCOPE)
endfunction()

# the host version found (YYYYMMDD): check it against the minimum and publish both forms
macro(_sphexlo_accept_lammps_version id where)
  if(NOT "${id}" MATCHES "^[0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9]$")
    message(FATAL_ERROR "SPH-EXLO: cannot tell the version of the LAMMPS in ${where} "
      "(got '${id}')")
  endif()
  set(SPHEXLO_LAMMPS_VERSION_ID "${id}")
  math(EXPR _sphexlo_y "${id} / 10000")
  math(EXPR _sphexlo_m "(${id} / 100) % 100 - 1")
  math(EXPR _sphexlo_d "${id} % 100")
  list(GET _sphexlo_months ${_sphexlo_m} _sphexlo_mon)
  set(SPHEXLO_LAMMPS_VERSION "${_sphexlo_d} ${_sphexlo_mon} ${_sphexlo_y}")
  if(SPHEXLO_LAMMPS_VERSION_ID LESS SPHEXLO_MIN_LAMMPS)
    message(FATAL_ERROR "SPH-EXLO needs LAMMPS ${SPHEXLO_MIN_LAMMPS_STRING} or newer, but the "
      "LAMMPS in ${where} is version ${SPHEXLO_LAMMPS_VERSION}. Older releases lack the "
      "interfaces the plugin uses (utils::missing_cmd_args, Modify::get_fix_by_style, "
      "Neighbor::add_request, Comm::forward_comm(Pair *)). Use a newer LAMMPS, for example "
      "the lammps wheel from PyPI or the current stable release.")
  endif()
endmacro()

# an installed LAMMPS with a CMake config (a cmake --install'ed build, or a package)
macro(_sphexlo_use_lammps_config where)
  target_link_libraries(sphexlo::lammps INTERFACE LAMMPS::lammps)
  # the public headers are installed in <prefix>/include/lammps; LAMMPS's own target
  # carries that folder only in some releases, so add it when it is missing
  get_target_property(_sphexlo_incs LAMMPS::lammps INTERFACE_INCLUDE_DIRECTORIES)
  set(_sphexlo_have_headers OFF)
  foreach(_dir IN LISTS _sphexlo_incs)
    if(EXISTS "${_dir}/lammps.h")
      set(_sphexlo_have_headers ON)
    elseif(EXISTS "${_dir}/lammps/lammps.h")
      target_include_directories(sphexlo::lammps INTERFACE "${_dir}/lammps")
      set(_sphexlo_have_headers ON)
    endif()
  endforeach()
  if(NOT _sphexlo_have_headers)
    get_filename_component(_dir "${LAMMPS_DIR}/../../../include/lammps" ABSOLUTE)
    if(NOT EXISTS "${_dir}/lammps.h")
      message(FATAL_ERROR "SPH-EXLO: the LAMMPS in ${where} has no installed headers "
        "(no lammps.h in ${_sphexlo_incs} nor in ${_dir}); configure LAMMPS with "
        "-D BUILD_SHARED_LIBS=on and run cmake --install")
    endif()
    target_include_directories(sphexlo::lammps INTERFACE "${_dir}")
  endif()
  _sphexlo_version_id("${LAMMPS_VERSION}" _sphexlo_id)
  _sphexlo_accept_lammps_version("${_sphexlo_id}" "${where}")
  message(STATUS "SPH-EXLO: building against LAMMPS ${SPHEXLO_LAMMPS_VERSION} from ${where}")
endmacro()

if(LAMMPS_SOURCE_DIR)
  # a source tree: headers only; the symbols come from the lmp executable or liblammps
  # that loads the plugin
  if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/lammps.h")
    message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} has no lammps.h")
  endif()
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_include_directories(sphexlo::lammps INTERFACE "${LAMMPS_SOURCE_DIR}")
  target_link_libraries(sphexlo::lammps INTERFACE MPI::MPI_CXX)
  _sphexlo_version_from_header("${LAMMPS_SOURCE_DIR}/version.h" _sphexlo_id)
  _sphexlo_accept_lammps_version("${_sphexlo_id}" "${LAMMPS_SOURCE_DIR}")
  message(STATUS "SPH-EXLO: building against the LAMMPS ${SPHEXLO_LAMMPS_VERSION} sources in "
    "${LAMMPS_SOURCE_DIR}")
  return()
endif()

if(LAMMPS_DIR)
  find_package(LAMMPS CONFIG REQUIRED PATHS "${LAMMPS_DIR}" NO_DEFAULT_PATH)
  _sphexlo_use_lammps_config("${LAMMPS_DIR}")
  return()
endif()

# The PyPI wheel. Its LAMMPSConfig.cmake cannot be used: its target LAMMPS::lmp points
# at a file that does not exist, which stops find_package with an error. Take the
# headers and liblammps.so from the installed Python package instead, and MPI (the
# mpich wheel) from the same Python environment.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" -c
      "import importlib.util, os, sys; s = importlib.util.find_spec('lammps'); print(os.path.dirname(s.origin) if s else ''); print(sys.prefix)"
    OUTPUT_VARIABLE _sphexlo_py_out OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _sphexlo_py_rc)
  if(_sphexlo_py_rc EQUAL 0)
    string(REPLACE "\n" ";" _sphexlo_py_out "${_sphexlo_py_out}")
    list(GET _sphexlo_py_out 0 _sphexlo_lammps_pkg)
    list(GET _sphexlo_py_out 1 _sphexlo_py_prefix)
  endif()
endif()

if(_sphexlo_lammps_pkg AND EXISTS "${_sphexlo_lammps_pkg}/include/lammps/lammps.h")
  find_library(SPHEXLO_LAMMPS_LIBRARY NAMES lammps PATHS "${_sphexlo_lammps_pkg}" NO_DEFAULT_PATH)
  find_path(SPHEXLO_MPI_INCLUDE mpi.h PATHS "${_sphexlo_py_prefix}/include" NO_DEFAULT_PATH)
  find_library(SPHEXLO_MPI_LIBRARY NAMES mpi PATHS "${_sphexlo_py_prefix}/lib" NO_DEFAULT_PATH)
  if(NOT SPHEXLO_LAMMPS_LIBRARY)
    message(FATAL_ERROR "no liblammps.so in ${_sphexlo_lammps_pkg}")
  endif()
  target_include_directories(sphexlo::lammps INTERFACE "${_sphexlo_lammps_pkg}/include/lammps")
  target_link_libraries(sphexlo::lammps INTERFACE "${SPHEXLO_LAMMPS_LIBRARY}")
  if(SPHEXLO_MPI_INCLUDE AND SPHEXLO_MPI_LIBRARY)
    target_include_directories(sphexlo::lammps INTERFACE "${SPHEXLO_MPI_INCLUDE}")
    target_link_libraries(sphexlo::lammps INTERFACE "${SPHEXLO_MPI_LIBRARY}")
    message(STATUS "SPH-EXLO: MPI from the Python environment: ${SPHEXLO_MPI_LIBRARY}")
  else()
    find_package(MPI REQUIRED COMPONENTS CXX)
    target_link_libraries(sphexlo::lammps INTERFACE MPI::MPI_CXX)
  endif()
  # the wheel ships no version.h, but a LAMMPSConfigVersion.cmake that is fine
  set(_sphexlo_cv "${_sphexlo_lammps_pkg}/cmake/LAMMPS/LAMMPSConfigVersion.cmake")
  if(NOT EXISTS "${_sphexlo_cv}")
    message(FATAL_ERROR "SPH-EXLO: the LAMMPS Python package in ${_sphexlo_lammps_pkg} has no "
      "cmake/LAMMPS/LAMMPSConfigVersion.cmake to tell its version")
  endif()
  _sphexlo_version_from_config_version("${_sphexlo_cv}" _sphexlo_id)
  _sphexlo_accept_lammps_version("${_sphexlo_id}" "${_sphexlo_lammps_pkg}")
  message(STATUS "SPH-EXLO: building against the LAMMPS ${SPHEXLO_LAMMPS_VERSION} Python "
    "package in ${_sphexlo_lammps_pkg}")
  return()
endif()

# last resort: a LAMMPS installed where CMake looks by default
find_package(LAMMPS CONFIG REQUIRED)
get_filename_component(LAMMPS_DIR "${LAMMPS_CONFIG}" DIRECTORY)
_sphexlo_use_lammps_config("${LAMMPS_DIR}")
