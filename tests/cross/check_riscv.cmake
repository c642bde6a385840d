# SPDX-License-Identifier: MIT
# Cross-compiler checks of the core for RISC-V, run by CTest as
#   cmake -DSRL_SOURCE_DIR=<repo> -DWORK_DIR=<scratch dir> -P tests/cross/check_riscv.cmake
#
# 1. fixed_agent_m0.cpp (the six learners in q16_16 and q4_12, three shapes) compiled for
#    RV32IMAC (-march=rv32imac -mabi=ilp32 -O2, the header setup of toolchains/rv32imac.cmake):
#    the object must reference no soft-float helper (__addsf3, __muldf3, __floatsidf, ...),
#    no libm function and no double-precision table of the core (the patterns of the Cortex-M0
#    check, symbols.cmake), and no integer multiply helper (__mulsi3, __muldi3): with the M
#    extension every product, 32 x 32 -> 64 bits included (mul, mulh, mulhu), is inline.
# 2. Negative controls compiled the same way, which must be caught: uses_float.cpp (float
#    and double arithmetic, an int-to-double conversion, expf), and uses_long_multiply.cpp
#    built for rv32iac (no M extension: __mulsi3, __muldi3).
# When riscv64-unknown-elf-g++ or picolibc is absent the test is skipped (the message starts
# with SRL_SKIP, which the test's SKIP_REGULAR_EXPRESSION matches); host/scripts/install-deps.sh
# test installs them.
cmake_minimum_required(VERSION 3.25)

foreach(_var SRL_SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "check_riscv.cmake: -D${_var}=... is required")
  endif()
endforeach()

find_program(SRL_RISCV_CXX riscv64-unknown-elf-g++)
find_program(SRL_RISCV_NM riscv64-unknown-elf-nm)
if(NOT SRL_RISCV_CXX OR NOT SRL_RISCV_NM OR NOT EXISTS /usr/lib/picolibc/riscv64-unknown-elf/include/string.h)
  message("SRL_SKIP: riscv64-unknown-elf-g++ / riscv64-unknown-elf-nm / picolibc not found; install Debian's "
          "gcc-riscv64-unknown-elf and picolibc-riscv64-unknown-elf (host/scripts/install-deps.sh test) to run the RISC-V cross checks")
  return()
endif()

# The firmware's header setup (C++ headers, picolibc), from the toolchain file itself.
set(SRL_CPU_FLAGS "-march=rv32imac -mabi=ilp32")
include("${SRL_SOURCE_DIR}/toolchains/riscv64-unknown-elf-common.cmake")
separate_arguments(_system UNIX_COMMAND "${SRL_CXX_SYSTEM_FLAGS}")

include("${CMAKE_CURRENT_LIST_DIR}/symbols.cmake")

file(MAKE_DIRECTORY "${WORK_DIR}")
set(_src "${SRL_SOURCE_DIR}/tests/cross")
set(_warnings -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Werror)
set(_common -std=c++17 -fno-exceptions -fno-rtti ${_warnings} ${_system} "-I${SRL_SOURCE_DIR}/include"
  "-I${SRL_SOURCE_DIR}/host/data/include" -O2)  # host/data/include: the registry's data sets (datasets.def)
set(_imac -march=rv32imac -mabi=ilp32)
set(_multiply_patterns "^__mul[sd]i3$")

# ---- 1. the fixed-point learners on RV32IMAC: no floating point, no multiply helper
set(_obj "${WORK_DIR}/fixed_agent_rv32imac.o")
srl_cross_compile(check_riscv "${SRL_RISCV_CXX}" "${_src}/fixed_agent_m0.cpp" "${_obj}" ${_common} ${_imac})
srl_cross_require_none(check_riscv "${SRL_RISCV_NM}" "${_obj}" "the fixed-point learners use floating point on rv32imac"
  ${SRL_FLOAT_SYMBOL_PATTERNS})
srl_cross_require_none(check_riscv "${SRL_RISCV_NM}" "${_obj}"
  "the fixed-point learners call a multiply helper on rv32imac (the M extension has the instructions)"
  ${_multiply_patterns})
message(STATUS "check_riscv: Agent<q16_16> and Agent<q4_12> (every learner, the paper's shapes) on rv32imac: "
               "no soft-float helper, no libm symbol, no __mulsi3/__muldi3")

# ---- 2. the detectors catch deliberately offending translation units
set(_ctl "${WORK_DIR}/uses_float_rv32imac.o")
srl_cross_compile(check_riscv "${SRL_RISCV_CXX}" "${_src}/uses_float.cpp" "${_ctl}" ${_common} ${_imac})
srl_cross_symbols(check_riscv "${SRL_RISCV_NM}" "${_ctl}" _caught ${SRL_FLOAT_SYMBOL_PATTERNS})
srl_cross_require_caught(check_riscv uses_float.cpp "${_caught}" __mulsf3 __muldf3 __floatsidf expf)
set(_ctl "${WORK_DIR}/uses_long_multiply_rv32iac.o")
srl_cross_compile(check_riscv "${SRL_RISCV_CXX}" "${_src}/uses_long_multiply.cpp" "${_ctl}" ${_common}
                  -march=rv32iac -mabi=ilp32)
srl_cross_symbols(check_riscv "${SRL_RISCV_NM}" "${_ctl}" _caught_mul ${_multiply_patterns})
srl_cross_require_caught(check_riscv "uses_long_multiply.cpp on rv32iac" "${_caught_mul}" __mulsi3 __muldi3)
list(APPEND _caught ${_caught_mul})
string(REPLACE ";" ", " _caught_text "${_caught}")
message(STATUS "check_riscv: negative controls caught: ${_caught_text}")
