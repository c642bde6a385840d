# SPDX-License-Identifier: MIT
# Everything that needs an operating system: data sets, the Eigen reference,
# the experiment runner and the `srl` command-line tool.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(data)  # srl_host_data: kinematics, data sets, CSV
add_subdirectory(experiment)  # srl_host_experiment: the replication grid, parts, outputs
add_subdirectory(reference)  # srl_reference: the double-precision Eigen reference (srl::ref)
add_subdirectory(simd)  # srl_host_simd: srl::Population on the CPU's widest vector set (<srl/host/simd.hpp>)
if(SRL_BUILD_BENCH)
  add_subdirectory(bench)  # srl_bench, srl_bench_trials: figures, not tests (docs/PERFORMANCE.md)
endif()
if(SRL_BUILD_HOST)
  add_subdirectory(cli)   # the `srl` tool
endif()

# srl_trace: the host half of the firmware's host-vs-target parity test (firmware/app). It
# shares the parser and trace loop of the firmware (io/include/srl_io). Every learner of the
# registry is compiled in, with each scalar name/C++ type pair and each <in>x<hidden>x<out>
# shape listed here (empty: the registry's scalars and shapes, cmake/registry.cmake).
if(SRL_BUILD_HOST)
  include("${PROJECT_SOURCE_DIR}/cmake/registry.cmake")
  set(SRL_TRACE_SCALARS "" CACHE STRING
      "srl_trace scalar types, as name=C++ type (e.g. q16_16=srl::q16_16; empty: every scalar of scalars.def)")
  set(SRL_TRACE_SHAPES "" CACHE STRING
      "srl_trace network shapes, <in>x<hidden>x<out> (empty: the shapes of datasets.def)")
  set(_trace_scalars ${SRL_TRACE_SCALARS})
  if(NOT _trace_scalars)
    srl_registry_scalars(_names TYPES _types)
    foreach(_name _type IN ZIP_LISTS _names _types)
      list(APPEND _trace_scalars "${_name}=${_type}")
    endforeach()
  endif()
  set(_trace_shapes ${SRL_TRACE_SHAPES})
  if(NOT _trace_shapes)
    srl_registry_shapes(_trace_shapes)
  endif()
  set(_scalars "")
  foreach(_s IN LISTS _trace_scalars)
    if(NOT _s MATCHES "^([A-Za-z_][A-Za-z0-9_]*)=(.+)$")
      message(FATAL_ERROR "SRL_TRACE_SCALARS: '${_s}' is not name=type")
    endif()
    string(APPEND _scalars "X(${CMAKE_MATCH_1},${CMAKE_MATCH_2})")
  endforeach()
  set(_shapes "")
  foreach(_s IN LISTS _trace_shapes)
    if(NOT _s MATCHES "^([1-9][0-9]*)x([1-9][0-9]*)x([1-9][0-9]*)$")
      message(FATAL_ERROR "SRL_TRACE_SHAPES: '${_s}' is not <in>x<hidden>x<out>")
    endif()
    string(APPEND _shapes "X(${CMAKE_MATCH_1},${CMAKE_MATCH_2},${CMAKE_MATCH_3})")
  endforeach()
  # Not part of "all": only the firmware parity tests need it (host/scripts/test-all.sh builds it).
  add_executable(srl_trace EXCLUDE_FROM_ALL tools/trace_main.cpp)
  target_compile_definitions(srl_trace PRIVATE "SRL_TRACE_SCALARS=${_scalars}" "SRL_TRACE_SHAPES=${_shapes}")
  # No fused multiply-add: the same float operations as the firmware (toolchains/ use the same flag).
  # -O1: every learner x scalar x shape with its checkpoint code in one file compiles in a third of
  # -O3's time; on x86-64 the optimisation level does not change a float result (SSE2, no
  # contraction), and the firmware parity tests compare its traces bit for bit.
  target_compile_options(srl_trace PRIVATE -ffp-contract=off -O1)
  target_link_libraries(srl_trace PRIVATE srl::srl srl_io CLI11::CLI11 srl_warnings)
  # the hybrid schedules' list, extra_learners.def (srl_trace runs them in float)
  target_include_directories(srl_trace PRIVATE ${PROJECT_SOURCE_DIR}/host/experiment/include)
endif()
