# SPDX-License-Identifier: MIT
# Cross-compiler checks of the core, run by CTest as
#   cmake -DSRL_SOURCE_DIR=<repo> -DWORK_DIR=<scratch dir> -P tests/cross/check_arm.cmake
#
# 1. fixed_agent_m0.cpp (the Agent for every rule and noise level, in q16_16 and q4_12)
#    compiled for a Cortex-M0 (-mcpu=cortex-m0 -mthumb -mfloat-abi=soft -O2): the object must
#    reference no soft-float helper (__aeabi_f*, __aeabi_d*, __aeabi_[u][il]2[fd], libgcc's
#    __addsf3-style names), no libm function (expf, exp, logf, ...) and no double-precision table of the core.
# 2. uses_float.cpp, compiled the same way, must be caught (float and double arithmetic,
#    an int-to-double conversion, expf): proves the detector works.
# 3. float_core_m4.cpp (the same in float) compiles for a Cortex-M4 without
#    exceptions or RTTI.
# When arm-none-eabi-g++ is absent the test is skipped (the message starts with SRL_SKIP,
# which the test's SKIP_REGULAR_EXPRESSION matches); host/scripts/install-deps.sh test installs it.
cmake_minimum_required(VERSION 3.25)

foreach(_var SRL_SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "check_arm.cmake: -D${_var}=... is required")
  endif()
endforeach()

find_program(SRL_ARM_CXX arm-none-eabi-g++)
find_program(SRL_ARM_NM arm-none-eabi-nm)
if(NOT SRL_ARM_CXX OR NOT SRL_ARM_NM)
  message("SRL_SKIP: arm-none-eabi-g++ / arm-none-eabi-nm not found; install Debian's gcc-arm-none-eabi "
          "and libstdc++-arm-none-eabi-newlib (host/scripts/install-deps.sh test) to run the cross checks")
  return()
endif()

file(MAKE_DIRECTORY "${WORK_DIR}")
set(_src "${SRL_SOURCE_DIR}/tests/cross")
set(_warnings -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Werror)
# host/data/include: the registry's data sets (datasets.def, a list with no code), for the shapes.
set(_common -std=c++17 -fno-exceptions -fno-rtti ${_warnings} "-I${SRL_SOURCE_DIR}/include"
  "-I${SRL_SOURCE_DIR}/host/data/include")
set(_m0 -mcpu=cortex-m0 -mthumb -mfloat-abi=soft -O2)

include("${CMAKE_CURRENT_LIST_DIR}/symbols.cmake")

# ---- 1. the fixed-point learners on a Cortex-M0: no floating point at all
set(_obj "${WORK_DIR}/fixed_agent_m0.o")
srl_cross_compile(check_arm "${SRL_ARM_CXX}" "${_src}/fixed_agent_m0.cpp" "${_obj}" ${_common} ${_m0})
srl_cross_require_none(check_arm "${SRL_ARM_NM}" "${_obj}" "the fixed-point learners use floating point on a Cortex-M0"
  ${SRL_FLOAT_SYMBOL_PATTERNS})
message(STATUS "check_arm: Agent<q16_16> and Agent<q4_12> (every learner, the paper's shapes) on cortex-m0: "
               "no soft-float helper, no libm symbol")

# ---- 2. the detector catches a deliberately float-using translation unit
set(_ctl "${WORK_DIR}/uses_float.o")
srl_cross_compile(check_arm "${SRL_ARM_CXX}" "${_src}/uses_float.cpp" "${_ctl}" ${_common} ${_m0})
srl_cross_symbols(check_arm "${SRL_ARM_NM}" "${_ctl}" _caught ${SRL_FLOAT_SYMBOL_PATTERNS})
srl_cross_require_caught(check_arm uses_float.cpp "${_caught}" __aeabi_fmul __aeabi_dmul __aeabi_i2d expf)
string(REPLACE ";" ", " _caught_text "${_caught}")
message(STATUS "check_arm: negative control caught: ${_caught_text}")

# ---- 3. the float core compiles for a Cortex-M4
srl_cross_compile(check_arm "${SRL_ARM_CXX}" "${_src}/float_core_m4.cpp" "${WORK_DIR}/float_core_m4.o" ${_common} -mcpu=cortex-m4)
message(STATUS "check_arm: Agent<float> (every learner) compiles for cortex-m4 -fno-exceptions -fno-rtti")
