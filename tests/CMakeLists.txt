# SPDX-License-Identifier: MIT
find_package(Catch2 2 REQUIRED)

# One Catch2 main, compiled once for every test executable.
add_library(srl_catch_main STATIC catch_main.cpp)
target_link_libraries(srl_catch_main PUBLIC Catch2::Catch2)
# Catch2's own runner: its speed does not matter and it is not the code under test, so it is
# built without optimisation, debug information or sanitizer instrumentation (the heaviest file
# of every test build otherwise).
target_compile_options(srl_catch_main PRIVATE -O0 -g0 $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-sanitize=all>)

# srl_add_catch_test(NAME src... [PREFIX p] [LIBS lib...] [LABELS label...]): a Catch2 executable
# with one CTest per test case, named <p><test case> (default p: NAME without "test_", and ':').
# The list is written after every link by catch_add_tests.cmake, which copes with any character
# in a test case name.
function(srl_add_catch_test name)
  cmake_parse_arguments(ARG "" "PREFIX" "LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE srl_catch_main srl::srl srl_warnings ${ARG_LIBS})
  # Release test programs at -O2, the level of the firmware's -O2 builds: a third less compile
  # time than -O3 for the same checks. The srl tool, srl_trace's callers and the experiment
  # library stay at the preset's -O3, and the replication tests check their output at it.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O2>)
  if(NOT DEFINED ARG_PREFIX)
    string(REGEX REPLACE "^test_" "" ARG_PREFIX "${name}:")
  endif()
  list(JOIN ARG_LABELS "|" _labels)
  set(_ctest_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_tests.cmake")
  add_custom_command(TARGET ${name} POST_BUILD
    BYPRODUCTS "${_ctest_file}"
    COMMAND "${CMAKE_COMMAND}"
            "-DEXECUTABLE=$<TARGET_FILE:${name}>"
            "-DCTEST_FILE=${_ctest_file}"
            "-DPREFIX=${ARG_PREFIX}"
            "-DWORKING_DIR=${CMAKE_CURRENT_BINARY_DIR}"
            "-DLABELS=${_labels}"
            -P "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/catch_add_tests.cmake"
    VERBATIM)
  # Until the executable is built, a placeholder test says so (and fails).
  set(_include "${CMAKE_CURRENT_BINARY_DIR}/${name}_include.cmake")
  file(WRITE "${_include}"
    "if(EXISTS \"${_ctest_file}\")\n"
    "  include(\"${_ctest_file}\")\n"
    "else()\n"
    "  add_test(${ARG_PREFIX}NOT_BUILT ${name}_NOT_BUILT)\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_include}")
endfunction()

# Sizes: the tests that include test_size.hpp, and tests/replicate/*.py, read SRL_TEST_SIZE
# (full, the default; reduced: the host-asan test preset), which shortens their long sweeps
# and runs without leaving out a code path. Label build-independent: a test whose result
# does not depend on how this tree is compiled (a cross compiler, Python, an install of the
# headers); host-release runs it, host-asan leaves it out. COST: the tests that take seconds
# start first, so that a first run (no timings recorded yet) does not end on them alone.
srl_add_catch_test(test_random test_random.cpp)
srl_add_catch_test(test_math test_math.cpp)
srl_add_catch_test(test_agent test_agent.cpp)
# The hybrid schedules against the learners they start and end as.
srl_add_catch_test(test_hybrid test_hybrid.cpp)
# srl::Population, each lane against its single Agent (population_check.hpp). At -O1: its many
# instantiations compile in under half of -O3's time, and the lanes' bits do not depend on the
# level (test_population_simd checks the vectorised code on every instruction set).
srl_add_catch_test(test_population test_population.cpp)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  # under the sanitizers a part of each case: every code path, at a fraction of the compile time
  target_compile_definitions(test_population PRIVATE SRL_TEST_POPULATION_SANITIZED)
else()
  set(_grid_names double float q16_16 q4_12)
  target_compile_options(test_population PRIVATE -O1)
  # the six learners x lanes 1, 3, 8, 16, one program per scalar (they build in parallel)
  foreach(_scalar IN ITEMS 0 1 2 3)
    list(GET _grid_names ${_scalar} _grid_name)
    srl_add_catch_test(test_population_${_grid_name} test_population_grid.cpp PREFIX "population_grid_${_grid_name}:")
    target_compile_definitions(test_population_${_grid_name} PRIVATE SRL_TEST_GRID_SCALAR=${_scalar})
    target_compile_options(test_population_${_grid_name} PRIVATE -O1)
  endforeach()
  # The vector paths of host/simd (SSE2, AVX2, AVX-512), compiled as the bench and the srl tool
  # compile them; it is about their code, which sanitizer builds do not have.
  srl_add_catch_test(test_population_simd test_population_simd.cpp LIBS srl_host_simd)
endif()
# Checkpoints: the byte layout by hand, round trips, every refusal.
srl_add_catch_test(test_checkpoint test_checkpoint.cpp)
srl_add_catch_test(test_input test_input.cpp)
srl_add_catch_test(test_no_heap test_no_heap.cpp)
# malloc/calloc/realloc calls from the test's own objects (the header-only core
# included) go through __wrap_* hooks that fail while armed.
target_link_options(test_no_heap PRIVATE "LINKER:--wrap=malloc,--wrap=calloc,--wrap=realloc")

# The two-slot checkpoint store against a flash model that loses power at every step.
srl_add_catch_test(test_checkpoint_store test_checkpoint_store.cpp)

srl_add_catch_test(test_kinematics test_kinematics.cpp LIBS srl_host_data)
srl_add_catch_test(test_dataset test_dataset.cpp LIBS srl_host_data)
srl_add_catch_test(test_loader test_loader.cpp LIBS srl_host_data)
# The files behind the srl tool and the I/O that srl_trace shares with the firmware
# (docs/RELIABILITY.md, "Files and the command line").
srl_add_catch_test(test_cli_files test_cli_files.cpp LIBS srl_host_data srl_host_experiment)
srl_add_catch_test(test_cli_io test_cli_io.cpp LIBS srl_io)
# The replication's runs in lockstep (host::run_tasks on srl::Population) against one Agent per run.
srl_add_catch_test(test_experiment_batch test_experiment_batch.cpp LIBS srl_host_data srl_host_experiment)
# The precision study's quantized-storage model and its parts (host/experiment/precision.hpp):
# plain double arithmetic and the shared part envelope, so Release only (not even built under
# the sanitizers).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  srl_add_catch_test(test_precision test_precision.cpp LIBS srl_host_data srl_host_experiment
    LABELS "precision;build-independent")
endif()

# Fixed point: the type, its integer math and sampler, the learners against double.
srl_add_catch_test(test_fixed test_fixed.cpp LABELS fixed)
srl_add_catch_test(test_fixed_math test_fixed_math.cpp LABELS fixed)
srl_add_catch_test(test_fixed_agent test_fixed_agent.cpp LABELS fixed)
# The word-level paths (32 x 32 -> 64-bit products from 16-bit halves, 32-bit saturating sums)
# against the int64 computations; and the type's and the math's whole suites built as for a
# Cortex-M0 (SRL_NO_LONG_MULTIPLY=1), so the host runs them on the words too.
srl_add_catch_test(test_fixed_words test_fixed_words.cpp LABELS fixed)
srl_add_catch_test(test_fixed_m0path PREFIX m0path: test_fixed.cpp test_fixed_math.cpp test_fixed_words.cpp test_fixed_layers.cpp LABELS fixed)
target_compile_definitions(test_fixed_m0path PRIVATE SRL_NO_LONG_MULTIPLY=1)
srl_add_catch_test(test_fixed_rounding test_fixed_rounding.cpp LABELS fixed)
srl_add_catch_test(test_fixed_layers test_fixed_layers.cpp LABELS fixed)
# arm-none-eabi: Agent<q16_16>/<q4_12> on a Cortex-M0 use no floating point (nm), with a
# negative control; the float core compiles for a Cortex-M4.
add_test(NAME cross:arm_fixed_no_float_and_m4_core
  COMMAND ${CMAKE_COMMAND} -DSRL_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cross
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cross/check_arm.cmake)
set_tests_properties(cross:arm_fixed_no_float_and_m4_core PROPERTIES
  LABELS "cross;build-independent" TIMEOUT 600 COST 40 SKIP_REGULAR_EXPRESSION "SRL_SKIP:")
# riscv64-unknown-elf: the same on RV32IMAC, and no multiply helper there (the M extension).
add_test(NAME cross:riscv_fixed_no_float_no_multiply_helper
  COMMAND ${CMAKE_COMMAND} -DSRL_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cross-riscv
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cross/check_riscv.cmake)
set_tests_properties(cross:riscv_fixed_no_float_no_multiply_helper PROPERTIES
  LABELS "cross;build-independent" TIMEOUT 600 COST 40 SKIP_REGULAR_EXPRESSION "SRL_SKIP:")
if(TARGET srl_cli)
  # `srl accuracy` prints the q4_12 table, its logistic row swept over all 65536 inputs.
  add_test(NAME cli:accuracy_q4_12 COMMAND srl_cli accuracy --format q4_12 --samples 2000 --draws 2000)
  set_tests_properties(cli:accuracy_q4_12 PROPERTIES LABELS fixed TIMEOUT 300 COST 10
    PASS_REGULAR_EXPRESSION "logistic\\(z\\) +\\[lowest, max\\] +65536 ")
endif()

# The installed package works for a downstream find_package(srl CONFIG REQUIRED).
add_test(NAME install:consumer_find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_install.cmake)
set_tests_properties(install:consumer_find_package PROPERTIES LABELS "install;build-independent" TIMEOUT 300 COST 5)
# One version everywhere: version.hpp, project(), the manifests, CHANGELOG.md, find_package calls.
add_test(NAME version:places_agree
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/version/check_version.py ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION})
add_test(NAME version:self_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/version/check_version.py --self-test)
set_tests_properties(version:places_agree version:self_test PROPERTIES LABELS "build-independent" TIMEOUT 60)
# An SPDX-License-Identifier line in every tracked source file (tools/spdx.py --fix adds it).
add_test(NAME spdx:every_source_file COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/spdx.py --check ${PROJECT_SOURCE_DIR})
add_test(NAME spdx:self_test COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/spdx.py --self-test)
set_tests_properties(spdx:every_source_file spdx:self_test PROPERTIES LABELS "build-independent" TIMEOUT 60)
# A consumer's own Cortex-M4F firmware project (tests/consumer/cortex-m4f: its toolchain file,
# startup code and linker script) by each CMake route: no warning or note in its build, no
# fused multiply-add in its objects, and under QEMU the host's reward trace (srl_trace).
if(TARGET srl_trace)
  foreach(_route add_subdirectory fetchcontent find_package)
    add_test(NAME consumer:m4f_${_route}
      COMMAND ${CMAKE_COMMAND} -DSRL_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-m4f-${_route}
              -DROUTE=${_route} -DTRACE_TOOL=$<TARGET_FILE:srl_trace> -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_cross.cmake)
    set_tests_properties(consumer:m4f_${_route} PROPERTIES
      LABELS "consumer;cross;build-independent" TIMEOUT 300 COST 30 SKIP_REGULAR_EXPRESSION "SRL_SKIP:")
  endforeach()
endif()
# Core vs the Eigen reference (host/reference): trial by trial, and over full runs.
srl_add_catch_test(test_parity_step test_parity_step.cpp LIBS srl_reference LABELS parity)
srl_add_catch_test(test_parity_run test_parity_run.cpp LIBS srl_reference srl_host_data LABELS parity)

# A reduced replication end to end: outputs, consistency, threads, shards, resume.
if(TARGET srl_cli)
  find_program(SRL_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
  add_test(NAME replicate:smoke
    COMMAND ${SRL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/replicate/check_replicate.py
            $<TARGET_FILE:srl_cli> ${CMAKE_CURRENT_BINARY_DIR}/replicate-smoke --with-report)
  set_tests_properties(replicate:smoke PROPERTIES LABELS replicate TIMEOUT 900 COST 20)
endif()

# The srl tool at its edges (tests/test_cli.py): bad command lines, files, full disks, locks,
# Ctrl-C, memory; one test per group. AddressSanitizer aborts where memory runs out instead of
# throwing, so the memory group (address-space limits) runs in the uninstrumented builds only;
# srl_trace is built by the host-release build preset, so the trace group runs there.
if(TARGET srl_cli)
  set(_cli_groups options lock disk merge interrupt report)
  set(_cli_sanitized "")
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
    set(_cli_sanitized --sanitized)
  else()
    list(APPEND _cli_groups memory)
  endif()
  if(CMAKE_BUILD_TYPE STREQUAL "Release" AND TARGET srl_trace)
    list(APPEND _cli_groups trace)
  endif()
  foreach(_g IN LISTS _cli_groups)
    add_test(NAME cli:${_g}
      COMMAND ${SRL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py --srl $<TARGET_FILE:srl_cli>
              --trace $<TARGET_FILE:srl_trace> --work ${CMAKE_CURRENT_BINARY_DIR}/cli-${_g}
              --group ${_g} ${_cli_sanitized})
    set_tests_properties(cli:${_g} PROPERTIES LABELS cli TIMEOUT 300 COST 5)
  endforeach()
endif()

# host/experiment/report.py: Quade test and post-hoc against published values, t-tests against
# scipy, and the report end to end on a synthetic folder (Debian's python3 with numpy/scipy/matplotlib).
add_test(NAME report:quade_and_ttest COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report/test_report.py)
set_tests_properties(report:quade_and_ttest PROPERTIES LABELS "report;build-independent" TIMEOUT 300 COST 30)
# The randomized ANOVA over the curves: hand-derived cases, a textbook repeated-measures ANOVA and
# brute-force relabeling, uniform p-values for identical learners, agreement with the F test on normal data.
add_test(NAME report:randomized_anova COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report/test_anova.py)
set_tests_properties(report:randomized_anova PROPERTIES LABELS "report;build-independent" TIMEOUT 300 COST 10)

# host/experiment/study.py's statistics against known answers: Holm by hand, paired tests on identical
# and shifted inputs, Wilcoxon and the t interval by hand, the ablation's contrasts and the hybrid's criterion.
add_test(NAME report:study_statistics COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report/test_study.py)
set_tests_properties(report:study_statistics PROPERTIES LABELS "report;build-independent" TIMEOUT 120 COST 3)
# srl replicate --learners and --switch-at, srl study ablation and hybrid end to end on a reduced grid:
# the six corners byte-identical to the paper's learners, a hybrid before its switch, bad lists, the
# studies' reports, shards of a study merged. Release only (host-asan's replicate:smoke covers the parts).
if(TARGET srl_cli)
  add_test(NAME replicate:learners_and_studies
    COMMAND ${SRL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/replicate/check_learners.py $<TARGET_FILE:srl_cli>
            ${CMAKE_CURRENT_BINARY_DIR}/learners-studies)
  set_tests_properties(replicate:learners_and_studies PROPERTIES LABELS "replicate;build-independent" TIMEOUT 600
    COST 15)
endif()
# The precision study's statistics on known answers (Holm, the one-sided test, the verdicts).
add_test(NAME report:precision_stats COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report/test_precision_stats.py)
set_tests_properties(report:precision_stats PROPERTIES LABELS "report;build-independent" TIMEOUT 120 COST 2)
# `srl study precision` end to end on a reduced grid: its double pass equal to srl replicate's
# runs, the formats from the ranges, threads, resume, shards combined with --from, damaged parts.
if(TARGET srl_cli)
  add_test(NAME study:precision_smoke
    COMMAND ${SRL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/replicate/check_precision.py $<TARGET_FILE:srl_cli>
            ${CMAKE_CURRENT_BINARY_DIR}/precision-smoke --with-report)
  set_tests_properties(study:precision_smoke PROPERTIES LABELS "study" TIMEOUT 300 COST 5)
endif()

# Reduced learning parity of the fixed-point learners with double (the full 50-run check is
# a benchmark: host/scripts/compare_runs.py on two `srl replicate` folders).
if(TARGET srl_cli)
  add_test(NAME replicate:fixed_point_parity
    COMMAND ${SRL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/replicate/check_fixed_parity.py $<TARGET_FILE:srl_cli>
            ${PROJECT_SOURCE_DIR}/host/scripts/compare_runs.py ${CMAKE_CURRENT_BINARY_DIR}/fixed-parity)
  set_tests_properties(replicate:fixed_point_parity PROPERTIES LABELS "replicate;fixed" TIMEOUT 900 COST 10)
endif()

# Scale-out: the Slurm and GNU parallel scripts on real engines (tests/cluster).
add_subdirectory(cluster)
# Packaging, examples and the quick start's figures (tests/examples/).
add_subdirectory(examples)
