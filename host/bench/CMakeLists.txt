# SPDX-License-Identifier: MIT
# srl_bench: ns per trial of every learner x shape x scalar type of the registry, next to the
# Eigen reference; operation counts and the machine's per-operation costs; the samplers alone.
# srl_bench_trials: runs N trials of one learner (the callgrind driver of docs/PERFORMANCE.md).
# Figures only: nothing here is a test (the machines are shared and noisy).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _srl_bench_cfg)
set(_srl_bench_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_srl_bench_cfg}}")
string(STRIP "${_srl_bench_flags}" _srl_bench_flags)

add_executable(srl_bench bench_main.cpp)
# srl_host_experiment: the registry's scalar types (srl/host/scalars.def).
target_link_libraries(srl_bench PRIVATE srl::srl srl_host_data srl_host_experiment srl_reference CLI11::CLI11
  srl_warnings)
target_compile_definitions(srl_bench PRIVATE
  "SRL_BENCH_FLAGS=\"${_srl_bench_flags}\"" "SRL_BENCH_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")

add_executable(srl_bench_trials trials_main.cpp)
target_link_libraries(srl_bench_trials PRIVATE srl::srl srl_host_data srl_host_experiment srl_reference srl_warnings)

# srl_bench_population: srl::Population vs the single Agent on every instruction set of host/simd,
# with callgrind's instruction counts when valgrind is installed (docs/PERFORMANCE.md, "Population").
add_executable(srl_bench_population population_main.cpp)
target_link_libraries(srl_bench_population PRIVATE srl::srl srl_host_simd srl_host_data srl_host_experiment srl_reference
  CLI11::CLI11 srl_warnings)
target_compile_definitions(srl_bench_population PRIVATE
  "SRL_BENCH_FLAGS=\"${_srl_bench_flags}\"" "SRL_BENCH_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")

# srl_bench_grid: the default replication grid in memory on srl::Population (as srl replicate
# computes it) and on one Agent per run, wall time on 2 threads; and the firmware's instruction
# counts from docs/FOOTPRINT.md beside their targets (docs/PERFORMANCE.md, "The replication grid").
add_executable(srl_bench_grid grid_main.cpp)
target_link_libraries(srl_bench_grid PRIVATE srl::srl srl_host_simd srl_host_data srl_host_experiment CLI11::CLI11
  Threads::Threads srl_warnings)
target_compile_definitions(srl_bench_grid PRIVATE "SRL_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
