# SPDX-License-Identifier: MIT
# The registry for CMake: the lists that C++ includes as X-macro files, read from those
# files, so that every list is written once.
#   include/srl/learners.def                     SRL_LEARNER(alias, "slug", "display name")
#   host/experiment/include/srl/host/extra_learners.def  SRL_HYBRID(alias, "slug", "display name") (and
#                                                the rule variants, SRL_VARIANT, which C++ and Python read)
#   host/data/include/srl/host/datasets.def      SRL_ARM(id, "display name"), SRL_SHAPE(in, hidden, out)
#   host/experiment/include/srl/host/scalars.def SRL_SCALAR(name, C++ type)
#
#   srl_registry_learners(<aliases> [SLUGS <var>])  SSRL;SURL;...        [ssrl;surl;...]
#   srl_registry_hybrids(<aliases> [SLUGS <var>])   HybridU2S;...        [hybrid-u2s;...]
#   srl_registry_arms(<ids>)                        puma;stanford
#   srl_registry_shapes(<networks> [DATA <var>])    3x20x3;6x7x3;6x7x6   [3x3;6x3;6x6]
#   srl_registry_scalars(<names> [TYPES <var>])     double;float;...     [double;float;srl::q16_16;...]
# In a project, each file read becomes a configure dependency: editing it re-runs CMake.
include_guard(GLOBAL)

# Sets <out> to the entries of <file> (relative to the repository) for <macro>, each entry
# the text between the parentheses; fails on an entry that does not match <form>.
function(_srl_registry_read file macro form out)
  get_filename_component(_path "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/../${file}" ABSOLUTE)
  if(NOT CMAKE_SCRIPT_MODE_FILE)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_path}")
  endif()
  file(STRINGS "${_path}" _lines REGEX "^${macro}\\(")
  set(_entries "")
  foreach(_line IN LISTS _lines)
    if(NOT _line MATCHES "^${macro}\\((${form})\\)$")
      message(FATAL_ERROR "${_path}: '${_line}' is not ${macro}(...) in the file's documented form")
    endif()
    list(APPEND _entries "${CMAKE_MATCH_1}")
  endforeach()
  if(NOT _entries)
    message(FATAL_ERROR "${_path}: no ${macro}(...) entries")
  endif()
  set(${out} "${_entries}" PARENT_SCOPE)
endfunction()

# Sets <out> to the aliases and <slugs> to the slugs of <file>'s <macro>(alias, "slug", "name") entries.
function(_srl_registry_aliases file macro out slugs)
  _srl_registry_read(${file} ${macro} "[A-Za-z_][A-Za-z0-9_]*, \"[a-z0-9-]+\", \"[^\"]+\"" _entries)
  set(_aliases "")
  set(_slugs "")
  foreach(_e IN LISTS _entries)
    string(REGEX MATCH "^([A-Za-z_][A-Za-z0-9_]*), \"([a-z0-9-]+)\"" _ "${_e}")
    list(APPEND _aliases "${CMAKE_MATCH_1}")
    list(APPEND _slugs "${CMAKE_MATCH_2}")
  endforeach()
  set(${out} "${_aliases}" PARENT_SCOPE)
  set(${slugs} "${_slugs}" PARENT_SCOPE)
endfunction()

function(srl_registry_learners out)
  cmake_parse_arguments(ARG "" "SLUGS" "" ${ARGN})
  _srl_registry_aliases(include/srl/learners.def SRL_LEARNER _aliases _slugs)
  set(${out} "${_aliases}" PARENT_SCOPE)
  if(ARG_SLUGS)
    set(${ARG_SLUGS} "${_slugs}" PARENT_SCOPE)
  endif()
endfunction()

function(srl_registry_hybrids out)
  cmake_parse_arguments(ARG "" "SLUGS" "" ${ARGN})
  _srl_registry_aliases(host/experiment/include/srl/host/extra_learners.def SRL_HYBRID _aliases _slugs)
  set(${out} "${_aliases}" PARENT_SCOPE)
  if(ARG_SLUGS)
    set(${ARG_SLUGS} "${_slugs}" PARENT_SCOPE)
  endif()
endfunction()

function(srl_registry_arms out)
  _srl_registry_read(host/data/include/srl/host/datasets.def SRL_ARM "[a-z_][a-z0-9_]*, \"[^\"]+\"" _entries)
  set(_ids "")
  foreach(_e IN LISTS _entries)
    string(REGEX MATCH "^[a-z_][a-z0-9_]*" _id "${_e}")
    list(APPEND _ids "${_id}")
  endforeach()
  set(${out} "${_ids}" PARENT_SCOPE)
endfunction()

function(srl_registry_shapes out)
  cmake_parse_arguments(ARG "" "DATA" "" ${ARGN})
  _srl_registry_read(host/data/include/srl/host/datasets.def SRL_SHAPE "[1-9][0-9]*, [1-9][0-9]*, [1-9][0-9]*"
    _entries)
  set(_networks "")
  set(_data "")
  foreach(_e IN LISTS _entries)
    string(REGEX MATCH "^([0-9]+), ([0-9]+), ([0-9]+)$" _ "${_e}")
    list(APPEND _networks "${CMAKE_MATCH_1}x${CMAKE_MATCH_2}x${CMAKE_MATCH_3}")
    list(APPEND _data "${CMAKE_MATCH_1}x${CMAKE_MATCH_3}")
  endforeach()
  set(${out} "${_networks}" PARENT_SCOPE)
  if(ARG_DATA)
    set(${ARG_DATA} "${_data}" PARENT_SCOPE)
  endif()
endfunction()

function(srl_registry_scalars out)
  cmake_parse_arguments(ARG "" "TYPES" "" ${ARGN})
  _srl_registry_read(host/experiment/include/srl/host/scalars.def SRL_SCALAR
    "[A-Za-z_][A-Za-z0-9_]*, [A-Za-z_:][A-Za-z0-9_:]*" _entries)
  set(_names "")
  set(_types "")
  foreach(_e IN LISTS _entries)
    string(REGEX MATCH "^([A-Za-z_][A-Za-z0-9_]*), (.+)$" _ "${_e}")
    list(APPEND _names "${CMAKE_MATCH_1}")
    list(APPEND _types "${CMAKE_MATCH_2}")
  endforeach()
  set(${out} "${_names}" PARENT_SCOPE)
  if(ARG_TYPES)
    set(${ARG_TYPES} "${_types}" PARENT_SCOPE)
  endif()
endfunction()
