# SPDX-License-Identifier: MIT
# Bare-metal firmware for Cortex-M0/M3/M4F/M7 and RV32IMAC/RV32IMAFC, run and tested under
# QEMU with semihosting. Configure with one of the toolchain files in toolchains/ (the
# firmware-* presets do this).
#
# No operating system, no C library, no heap: the runtime (runtime/) brings its own startup
# code, vector table or trap entry, memcpy/memset and semihosting I/O; executables link with
# -nostdlib against libgcc only (soft-float and division helpers), so any use of malloc, free,
# operator new or printf fails to link (tested below).
#
# What differs between the architectures: the startup file (runtime/cortex-m/, runtime/riscv/),
# the section layout (ld/cortex-m.ld, ld/riscv.ld), the QEMU program, the one instruction of
# a semihosting call, and what the fault test executes; the rest of the runtime is shared.
if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "firmware/: configure with a toolchain file from toolchains/, e.g. "
                      "cmake --preset firmware-cortex-m4f")
endif()
if(NOT SRL_QEMU_MACHINE)
  message(FATAL_ERROR "firmware/: SRL_QEMU_MACHINE is not set (the toolchain files in toolchains/ set it)")
endif()

if(CMAKE_SYSTEM_PROCESSOR STREQUAL "arm")
  set(SRL_FW_ARCH cortex-m)
  set(_qemu_program qemu-system-arm)
elseif(CMAKE_SYSTEM_PROCESSOR STREQUAL "riscv32")
  set(SRL_FW_ARCH riscv)
  set(_qemu_program qemu-system-riscv32)
else()
  message(FATAL_ERROR "firmware/: no runtime for the processor '${CMAKE_SYSTEM_PROCESSOR}' (arm or riscv32)")
endif()

set(SRL_FW_LINKER_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/ld/${SRL_QEMU_MACHINE}.ld")
if(NOT EXISTS "${SRL_FW_LINKER_SCRIPT}")
  file(GLOB _scripts RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}/ld" "${CMAKE_CURRENT_SOURCE_DIR}/ld/*.ld")
  message(FATAL_ERROR "firmware/: no linker script for the machine '${SRL_QEMU_MACHINE}' "
                      "(firmware/ld has: ${_scripts})")
endif()

# The binutils of the compiler's own prefix (arm-none-eabi-size, riscv64-unknown-elf-size).
get_filename_component(_compiler_name "${CMAKE_CXX_COMPILER}" NAME)
string(REGEX REPLACE "g\\+\\+$" "" _tool_prefix "${_compiler_name}")
find_program(SRL_QEMU_SYSTEM ${_qemu_program} REQUIRED)
find_program(SRL_FW_SIZE ${_tool_prefix}size REQUIRED)
set(SRL_QEMU_TIMEOUT 300 CACHE STRING "Seconds a firmware test may run under QEMU")
# Options of every QEMU run besides the machine: the CPU model (RISC-V: which extensions), and
# on RISC-V's virt board no boot firmware (the hart starts in machine mode at the firmware).
# Cached (internal) for host/scripts/footprint.sh, which runs the build tree's firmware too.
set(_qemu_options "")
if(SRL_QEMU_CPU)
  list(APPEND _qemu_options -cpu "${SRL_QEMU_CPU}")
endif()
if(SRL_QEMU_MACHINE STREQUAL "virt")
  list(APPEND _qemu_options -bios none)
endif()
set(SRL_QEMU_OPTIONS "${_qemu_options}" CACHE INTERNAL "QEMU options besides -M")

# ------------------------------------------------------------------ runtime
add_library(srl_fw_runtime OBJECT
  runtime/${SRL_FW_ARCH}/startup.cpp
  runtime/semihost.cpp
  runtime/console.cpp
  runtime/libc.cpp)
target_include_directories(srl_fw_runtime PUBLIC runtime/include)
target_link_libraries(srl_fw_runtime PUBLIC srl_io)
target_compile_features(srl_fw_runtime PUBLIC cxx_std_17)
# -Wdouble-promotion: the FPUs are single precision (M4F, RV32IMAFC) or the CPU has none (M0,
# M3, RV32IMAC), so an unintended float -> double promotion costs a soft-float call: make it an error.
target_compile_options(srl_fw_runtime PUBLIC -Wdouble-promotion)
target_link_libraries(srl_fw_runtime PUBLIC srl_warnings)
# memcpy/memset must not be recognised as loops to replace with calls to themselves.
set_source_files_properties(runtime/libc.cpp PROPERTIES COMPILE_OPTIONS -fno-tree-loop-distribute-patterns)
target_link_options(srl_fw_runtime INTERFACE
  -nostdlib
  "-L${CMAKE_CURRENT_SOURCE_DIR}/ld"
  "-T${SRL_FW_LINKER_SCRIPT}"
  -Wl,--gc-sections
  -Wl,--no-warn-rwx-segments)
# libgcc only: soft-float and integer division helpers (after the objects on the link line).
target_link_libraries(srl_fw_runtime INTERFACE gcc)

# srl_add_firmware(<name> <source>...): a firmware ELF (<name>.elf) with a link map, and its
# section sizes printed after every link.
function(srl_add_firmware name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE srl_fw_runtime)
  set_target_properties(${name} PROPERTIES
    SUFFIX ".elf"
    LINK_DEPENDS "${SRL_FW_LINKER_SCRIPT};${CMAKE_CURRENT_FUNCTION_LIST_DIR}/ld/${SRL_FW_ARCH}.ld;${CMAKE_CURRENT_FUNCTION_LIST_DIR}/ld/checks.ld")
  target_link_options(${name} PRIVATE "-Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map")
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND "${SRL_FW_SIZE}" "$<TARGET_FILE:${name}>"
    VERBATIM)
endfunction()

# srl_add_qemu_test(NAME <test> TARGET <firmware> [APPEND <text>] [EXPECT_EXIT <n>]
#                   [EXPECT_STDOUT_FILE <file>] [STDOUT_REGEX <re>] [STDERR_REGEX <re>]
#                   [HOST_COMMAND <program> <arg>...] [HOST_MISSING_HINT <text>])
# A CTest (label qemu) that runs the firmware under QEMU and checks it: see cmake/qemu_test.cmake.
function(srl_add_qemu_test)
  cmake_parse_arguments(ARG ""
    "NAME;TARGET;APPEND;EXPECT_EXIT;EXPECT_STDOUT_FILE;STDOUT_REGEX;STDERR_REGEX;HOST_MISSING_HINT;SAVE_STDOUT"
    "HOST_COMMAND" ${ARGN})
  string(REPLACE ";" "|" _qemu_options "${SRL_QEMU_OPTIONS}")
  set(_defs
    "-DQEMU=${SRL_QEMU_SYSTEM}"
    "-DMACHINE=${SRL_QEMU_MACHINE}"
    "-DQEMU_OPTIONS=${_qemu_options}"
    "-DELF=$<TARGET_FILE:${ARG_TARGET}>"
    "-DTIMEOUT=${SRL_QEMU_TIMEOUT}")
  foreach(_opt APPEND EXPECT_EXIT EXPECT_STDOUT_FILE STDOUT_REGEX STDERR_REGEX HOST_MISSING_HINT SAVE_STDOUT)
    if(DEFINED ARG_${_opt})
      list(APPEND _defs "-D${_opt}=${ARG_${_opt}}")
    endif()
  endforeach()
  if(ARG_HOST_COMMAND)
    string(REPLACE ";" "|" _host "${ARG_HOST_COMMAND}")
    list(APPEND _defs "-DHOST_COMMAND=${_host}")
  endif()
  add_test(NAME ${ARG_NAME}
    COMMAND "${CMAKE_COMMAND}" ${_defs} -P "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/cmake/qemu_test.cmake")
  set_tests_properties(${ARG_NAME} PROPERTIES LABELS qemu TIMEOUT ${SRL_QEMU_TIMEOUT})
endfunction()

# ------------------------------------------------------------------ runtime tests
srl_add_firmware(fw_selftest tests/selftest.cpp)
target_link_libraries(fw_selftest PRIVATE srl::srl)  # the core checks: finiteness marks, the range check and saturation
srl_add_qemu_test(NAME fw_selftest TARGET fw_selftest
  APPEND "${CMAKE_CURRENT_SOURCE_DIR}/tests/data/hello.txt"
  EXPECT_EXIT 0
  EXPECT_STDOUT_FILE "${CMAKE_CURRENT_SOURCE_DIR}/tests/selftest.expected"
  STDERR_REGEX "selftest: static RAM [0-9]+ B, stack peak [0-9]+ B")

srl_add_firmware(fw_exit_code tests/exit_code.cpp)
srl_add_qemu_test(NAME fw_exit_code TARGET fw_exit_code EXPECT_EXIT 42 STDERR_REGEX "exit_code: returning 42")

srl_add_firmware(fw_fault tests/fault.cpp)
if(SRL_FW_ARCH STREQUAL "riscv")
  # An illegal instruction (unimp) is a fault; ecall, which nothing handles, is exception 11.
  set(_fault_report "\\*\\*\\* fault: mcause=0x00000002 mepc=0x[0-9a-f]+ mtval=0x[0-9a-f]+")
  set(_unexpected_report "\\*\\*\\* unexpected exception: mcause=0x0000000b")
else()
  # An undefined instruction (udf) escalates to HardFault; svc, which nothing handles, is exception 11.
  set(_fault_report "\\*\\*\\* HardFault: pc=0x[0-9a-f]+ lr=0x[0-9a-f]+")
  set(_unexpected_report "\\*\\*\\* unexpected exception: ipsr=0x0000000b")
endif()
srl_add_qemu_test(NAME fw_hard_fault TARGET fw_fault APPEND udf EXPECT_EXIT 100 STDERR_REGEX "${_fault_report}")
srl_add_qemu_test(NAME fw_unhandled_exception TARGET fw_fault APPEND svc EXPECT_EXIT 101 STDERR_REGEX "${_unexpected_report}")

# Heap-free by construction: these programs must fail to link. They are not part of `all`;
# the tests build them (one at a time: they share this build tree) and expect the linker's
# refusal. WILL_FAIL alone would also pass on unrelated errors, so the message is matched.
srl_add_firmware(fw_link_malloc tests/link_malloc.cpp)
srl_add_firmware(fw_link_new tests/link_new.cpp)
srl_add_firmware(fw_link_malloc_libc tests/link_malloc.cpp)
if(SRL_FW_ARCH STREQUAL "riscv")
  target_link_libraries(fw_link_malloc_libc PRIVATE "${SRL_PICOLIBC_LIB_DIR}/libc.a")  # picolibc
else()
  target_link_libraries(fw_link_malloc_libc PRIVATE c nosys)  # newlib
endif()
set_target_properties(fw_link_malloc fw_link_new fw_link_malloc_libc PROPERTIES EXCLUDE_FROM_ALL ON)
foreach(_case
    "fw_link_malloc|undefined reference to `malloc'"
    "fw_link_new|undefined reference to `operator new"
    "fw_link_malloc_libc|srl firmware is heap-free: malloc")
  string(REPLACE "|" ";" _case "${_case}")
  list(GET _case 0 _target)
  list(GET _case 1 _message)
  add_test(NAME ${_target}_must_not_link
    COMMAND "${CMAKE_COMMAND}" --build "${CMAKE_BINARY_DIR}" --target ${_target})
  set_tests_properties(${_target}_must_not_link PROPERTIES
    LABELS "qemu;link"
    PASS_REGULAR_EXPRESSION "${_message}"
    RESOURCE_LOCK srl_firmware_build_tree
    TIMEOUT 120)
endforeach()

add_subdirectory(app)

# Footprint and instruction-count benchmark firmware (host/scripts/footprint.sh turns it on).
option(SRL_FW_BENCH "Build the footprint/cost benchmark firmware (firmware/bench)" OFF)
if(SRL_FW_BENCH)
  add_subdirectory(bench)
endif()
