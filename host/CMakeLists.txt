# Everything that needs an operating system: data sets, the Eigen reference,
# the experiment runner and the `srl` command-line tool.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# (sub-libraries are added below by their own issues)
add_subdirectory(data)  # srl_host_data: kinematics, data sets, CSV
add_subdirectory(experiment)  # srl_host_experiment: the replication grid, parts, outputs
add_subdirectory(reference)  # srl_reference: the double-precision Eigen reference (srl::ref)
if(SRL_BUILD_BENCH)
  add_subdirectory(bench)  # srl_bench, srl_bench_trials: figures, not tests (docs/PERFORMANCE.md)
endif()
if(SRL_BUILD_HOST)
  add_subdirectory(cli)   # the `srl` tool
endif()

# srl_trace: the host half of the firmware's host-vs-target parity test (firmware/app). It
# shares the parser and trace loop of the firmware (io/include/srl_io). Each scalar
# name/C++ type pair and each <in>x<hidden>x<out> shape listed here is compiled in.
if(SRL_BUILD_HOST)
  set(SRL_TRACE_SCALARS "float=float;double=double;q16_16=srl::q16_16;q4_12=srl::q4_12" CACHE STRING
      "srl_trace scalar types, as name=C++ type (e.g. q16_16=srl::q16_16)")
  set(SRL_TRACE_SHAPES "3x20x3;6x7x3;6x7x6" CACHE STRING "srl_trace network shapes, <in>x<hidden>x<out>")
  set(_scalars "")
  foreach(_s IN LISTS SRL_TRACE_SCALARS)
    if(NOT _s MATCHES "^([A-Za-z_][A-Za-z0-9_]*)=(.+)$")
      message(FATAL_ERROR "SRL_TRACE_SCALARS: '${_s}' is not name=type")
    endif()
    string(APPEND _scalars "X(${CMAKE_MATCH_1},${CMAKE_MATCH_2})")
  endforeach()
  set(_shapes "")
  foreach(_s IN LISTS SRL_TRACE_SHAPES)
    if(NOT _s MATCHES "^([1-9][0-9]*)x([1-9][0-9]*)x([1-9][0-9]*)$")
      message(FATAL_ERROR "SRL_TRACE_SHAPES: '${_s}' is not <in>x<hidden>x<out>")
    endif()
    string(APPEND _shapes "X(${CMAKE_MATCH_1},${CMAKE_MATCH_2},${CMAKE_MATCH_3})")
  endforeach()
  # Not part of "all": only the firmware parity tests need it (host/scripts/test-all.sh builds it).
  add_executable(srl_trace EXCLUDE_FROM_ALL tools/trace_main.cpp)
  target_compile_definitions(srl_trace PRIVATE "SRL_TRACE_SCALARS=${_scalars}" "SRL_TRACE_SHAPES=${_shapes}")
  # No fused multiply-add: the same float operations as the firmware (toolchains/ use the same flag).
  target_compile_options(srl_trace PRIVATE -ffp-contract=off)
  target_link_libraries(srl_trace PRIVATE srl::srl srl_io CLI11::CLI11 srl_warnings)
endif()
