cmake_minimum_required(VERSION 3.25)

# The version lives in include/srl/version.hpp; read it so there is one source.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/srl/version.hpp" _srl_ver REGEX "#define SRL_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(_part MAJOR MINOR PATCH)
  string(REGEX REPLACE ".*#define SRL_VERSION_${_part} ([0-9]+).*" "\\1" SRL_VERSION_${_part} "${_srl_ver}")
endforeach()

project(srl
  VERSION ${SRL_VERSION_MAJOR}.${SRL_VERSION_MINOR}.${SRL_VERSION_PATCH}
  DESCRIPTION "Heap-free stochastic-synapse reinforcement learners (SSRL, SURL, SNRL, REINFORCE SUN)"
  LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

if(CMAKE_CROSSCOMPILING)
  set(_srl_host_default OFF)
else()
  set(_srl_host_default ${PROJECT_IS_TOP_LEVEL})
endif()
option(SRL_BUILD_HOST "Build the host harness (data sets, reference, srl tool)" ${_srl_host_default})
option(SRL_BUILD_TESTS "Build the host tests" ${_srl_host_default})
option(SRL_BUILD_FIRMWARE "Build the bare-metal firmware (cross builds only)" ${CMAKE_CROSSCOMPILING})
option(SRL_BUILD_BENCH "Build the host benchmarks" OFF)
option(SRL_BUILD_FUZZ "Build the libFuzzer targets (clang)" OFF)

# ---------------------------------------------------------------- the core
add_library(srl INTERFACE)
add_library(srl::srl ALIAS srl)
target_include_directories(srl INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(srl INTERFACE cxx_std_17)

install(TARGETS srl EXPORT srlTargets)
install(DIRECTORY include/srl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT srlTargets NAMESPACE srl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/srl)
configure_package_config_file(cmake/srlConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/srlConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/srl)
# The core is header-only: any architecture may use an installed copy.
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/srlConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/srlConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/srlConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/srl)

# ---------------------------------------------------------------- warnings
# Project-internal (not installed): the warning set every host target of ours compiles with.
add_library(srl_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(srl_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Werror)
endif()

# ---------------------------------------------------------------- host/target I/O
# Project-internal (not installed): the CSV reader, text lines and trace loop that the
# firmware and the host's srl_trace share, so both parse and print with the same code.
add_library(srl_io INTERFACE)
target_include_directories(srl_io INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/io/include)
target_link_libraries(srl_io INTERFACE srl::srl)

if(SRL_BUILD_HOST OR SRL_BUILD_TESTS OR SRL_BUILD_BENCH OR SRL_BUILD_FUZZ)
  add_subdirectory(host)
endif()
if(SRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SRL_BUILD_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
if(SRL_BUILD_FIRMWARE)
  enable_testing()
  add_subdirectory(firmware)
endif()
