# SPDX-License-Identifier: MIT
# srl_host_experiment: the paper's grid (every learner x data set x run), its part files and
# its outputs, for every scalar type of scalars.def.
include("${PROJECT_SOURCE_DIR}/cmake/registry.cmake")

# One translation unit per scalar (they compile in parallel), generated from the registry.
srl_registry_scalars(_names TYPES _types)
set(_run_sources "")
foreach(SRL_SCALAR_NAME SRL_SCALAR_TYPE IN ZIP_LISTS _names _types)
  set(_src "${CMAKE_CURRENT_BINARY_DIR}/run_${SRL_SCALAR_NAME}.cpp")
  configure_file(src/run_scalar.cpp.in "${_src}" @ONLY)
  list(APPEND _run_sources "${_src}")
endforeach()

# The source hash that keys the part files (with the version): every file that decides a
# task's numbers, i.e. the core, the data sets and the experiment, hashed at build time
# whenever one of them changes (cmake/source_hash.cmake), so parts computed by other code are
# never reused. The list is globbed at configure time; CONFIGURE_DEPENDS re-globs on a new file.
file(GLOB_RECURSE _hashed CONFIGURE_DEPENDS RELATIVE "${PROJECT_SOURCE_DIR}"
  "${PROJECT_SOURCE_DIR}/include/srl/*"
  "${PROJECT_SOURCE_DIR}/host/data/include/*" "${PROJECT_SOURCE_DIR}/host/data/src/*"
  "${PROJECT_SOURCE_DIR}/host/experiment/include/*" "${PROJECT_SOURCE_DIR}/host/experiment/src/*")
list(JOIN _hashed "\n" _hashed_text)
set(_hash_list "${CMAKE_CURRENT_BINARY_DIR}/source_hash_files.txt")
file(CONFIGURE OUTPUT "${_hash_list}" CONTENT "${_hashed_text}\n")
set(_hash_header "${CMAKE_CURRENT_BINARY_DIR}/generated/srl_source_hash.hpp")
list(TRANSFORM _hashed PREPEND "${PROJECT_SOURCE_DIR}/" OUTPUT_VARIABLE _hashed_paths)
add_custom_command(OUTPUT "${_hash_header}"
  COMMAND "${CMAKE_COMMAND}" "-DROOT=${PROJECT_SOURCE_DIR}" "-DLIST_FILE=${_hash_list}" "-DOUTPUT=${_hash_header}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/source_hash.cmake"
  DEPENDS ${_hashed_paths} "${_hash_list}" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/source_hash.cmake"
  COMMENT "Hashing the experiment's sources (part-file key)"
  VERBATIM)

add_library(srl_host_experiment STATIC
  src/experiment.cpp
  ${_run_sources}
  src/parts.cpp
  src/pool.cpp
  src/outputs.cpp
  src/precision.cpp
  "${_hash_header}")
target_include_directories(srl_host_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(srl_host_experiment PUBLIC srl_host_data srl::srl Threads::Threads PRIVATE srl_warnings)
