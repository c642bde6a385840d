# SPDX-License-Identifier: MIT
# srl_host_simd: <srl/host/simd.hpp> (srl::Population on the widest vector set of the CPU, chosen
# at run time) and the flags its lane loops want: `omp simd` (-fopenmp-simd, SRL_OPENMP_SIMD=1) and,
# for GCC on x86, the hardware gathers that its generic tuning leaves out.
add_library(srl_host_simd INTERFACE)
target_include_directories(srl_host_simd INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(srl_host_simd INTERFACE srl::srl)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(srl_host_simd INTERFACE -fopenmp-simd)
  target_compile_definitions(srl_host_simd INTERFACE SRL_OPENMP_SIMD=1)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
  target_compile_options(srl_host_simd INTERFACE "-mtune-ctrl=use_gather,use_gather_2parts,use_gather_4parts")
endif()
