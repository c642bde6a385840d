# SPDX-License-Identifier: MIT
# The example application: a learner chosen at build time runs over a data set that it reads
# from the host through semihosting (SYS_OPEN/SYS_READ; the path comes from the command line,
# QEMU -append, or defaults to SRL_FW_DEFAULT_DATASET) and prints the reward trace.
#
# Build-time choices (cache variables):
#   SRL_FW_LEARNER  a learner's alias in include/srl/learners.def: SSRL (default), ReinforceS, ...
#   SRL_FW_SCALAR   float (default), double; a fixed-point type by its srl:: name (q16_16, ...)
#   SRL_FW_SHAPE    <inputs>x<hidden>x<outputs>, default 6x7x6 (the paper's 6x6 network)
#   SRL_FW_SEED     the Agent's seed
#   SRL_FW_EXTRA_SCALARS  further scalars the app is also built for (srl_app_<scalar>), each
#                   with the parity tests against the host
#   SRL_FW_EXTRA_LEARNERS  further learners the app is also built for (srl_app_<alias>): hybrid
#                   schedules of host/experiment/include/srl/host/extra_learners.def (HybridU2S,
#                   ...), for SRL_FW_SCALAR float, each with its parity test
#
# Tests (label qemu): the firmware's trace must equal, byte for byte, the trace the host tool
# srl_trace prints for the same learner, seed and data (host/tools/trace_main.cpp). srl_trace
# and the `srl dataset` generator are built for the host by a sub-build of this source tree
# in <build>/host-tools (ExternalProject, plain host compiler) unless SRL_HOST_TRACE_TOOL and
# SRL_HOST_SRL_TOOL name existing programs (e.g. from build/host-release).
include(ExternalProject)
include("${CMAKE_CURRENT_SOURCE_DIR}/../cmake/synthetic_csv.cmake")
include("${PROJECT_SOURCE_DIR}/cmake/registry.cmake")

srl_registry_learners(_learners)
string(REPLACE ";" ", " _learner_list "${_learners}")
set(SRL_FW_LEARNER SSRL CACHE STRING "Learner of the firmware app, an alias of learners.def: ${_learner_list}")
set_property(CACHE SRL_FW_LEARNER PROPERTY STRINGS ${_learners})
set(SRL_FW_SCALAR float CACHE STRING "Scalar type of the firmware app: float, double, or a fixed-point type's srl:: name")
set(SRL_FW_SHAPE 6x7x6 CACHE STRING "Network shape of the firmware app: <inputs>x<hidden>x<outputs>")
set(SRL_FW_SEED 1 CACHE STRING "The firmware app's Agent seed (unsigned 64-bit)")
set(SRL_FW_EXTRA_SCALARS "" CACHE STRING "Further fixed-point scalars the firmware app is built and parity-tested for (e.g. q4_12)")
set(SRL_FW_EXTRA_LEARNERS "" CACHE STRING "Further learners the firmware app is built and parity-tested for: hybrid schedules (HybridU2S, ...)")
set(SRL_FW_TRIALS 0 CACHE STRING "Rows the firmware app runs when not told (0 = the whole data set)")
set(SRL_FW_TEST_TRIALS 20000 CACHE STRING "Rows of the generated data sets the firmware app tests run")
set(SRL_HOST_TRACE_TOOL "" CACHE FILEPATH "Host srl_trace for the parity tests (empty: build it in <build>/host-tools)")
set(SRL_HOST_SRL_TOOL "" CACHE FILEPATH "Host `srl` tool that generates the test data sets (empty: build it in <build>/host-tools)")

if(NOT SRL_FW_LEARNER IN_LIST _learners)
  message(FATAL_ERROR "SRL_FW_LEARNER '${SRL_FW_LEARNER}' is not one of: ${_learner_list}")
endif()
if(NOT SRL_FW_SHAPE MATCHES "^([1-9][0-9]*)x([1-9][0-9]*)x([1-9][0-9]*)$")
  message(FATAL_ERROR "SRL_FW_SHAPE '${SRL_FW_SHAPE}' is not <inputs>x<hidden>x<outputs> (e.g. 6x7x6)")
endif()
set(_in ${CMAKE_MATCH_1})
set(_hidden ${CMAKE_MATCH_2})
set(_out ${CMAKE_MATCH_3})
if(NOT SRL_FW_SEED MATCHES "^[0-9]+$" OR NOT SRL_FW_TRIALS MATCHES "^[0-9]+$" OR NOT SRL_FW_TEST_TRIALS MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "SRL_FW_SEED, SRL_FW_TRIALS and SRL_FW_TEST_TRIALS must be unsigned decimal numbers "
                      "(got '${SRL_FW_SEED}', '${SRL_FW_TRIALS}', '${SRL_FW_TEST_TRIALS}')")
endif()
if(NOT SRL_FW_SCALAR MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
  message(FATAL_ERROR "SRL_FW_SCALAR '${SRL_FW_SCALAR}' is not a type name (float, double, q16_16, ...)")
endif()
if(SRL_FW_SCALAR STREQUAL "float" OR SRL_FW_SCALAR STREQUAL "double")
  set(_scalar_type ${SRL_FW_SCALAR})
else()
  set(_scalar_type "srl::${SRL_FW_SCALAR}")  # the fixed-point types live in namespace srl
endif()

# A small synthetic data set of the app's shape: the default data set, and the first test.
set(_synthetic "${CMAKE_CURRENT_BINARY_DIR}/data/synthetic-${_in}x${_out}.csv")
srl_write_synthetic_csv("${_synthetic}" ${_in} ${_out} 200 12345)
# A malformed one: two good rows, then a row whose second field is not a number.
file(STRINGS "${_synthetic}" _rows LIMIT_COUNT 3)
list(GET _rows 0 _r0)
list(GET _rows 1 _r1)
list(GET _rows 2 _r2)
string(REGEX REPLACE "^([^,]*),[^,]*" "\\1,oops" _r3 "${_r2}")
set(_bad "${CMAKE_CURRENT_BINARY_DIR}/data/malformed-${_in}x${_out}.csv")
file(CONFIGURE OUTPUT "${_bad}" CONTENT "${_r0}\n${_r1}\n${_r2}\n${_r3}\n")

srl_add_firmware(srl_app main.cpp)
target_link_libraries(srl_app PRIVATE srl::srl)
target_compile_definitions(srl_app PRIVATE
  "SRL_FW_LEARNER=${SRL_FW_LEARNER}"
  "SRL_FW_SCALAR=${_scalar_type}"
  "SRL_FW_IN=${_in}"
  "SRL_FW_HIDDEN=${_hidden}"
  "SRL_FW_OUT=${_out}"
  "SRL_FW_SEED=${SRL_FW_SEED}ULL"
  "SRL_FW_TRIALS=${SRL_FW_TRIALS}ULL"
  "SRL_FW_DEFAULT_DATASET=\"${_synthetic}\"")

# ------------------------------------------------------------------ host tools
set(_trace_tool "${SRL_HOST_TRACE_TOOL}")
set(_srl_tool "${SRL_HOST_SRL_TOOL}")
if(_trace_tool STREQUAL "" OR _srl_tool STREQUAL "")
  set(_host_dir "${CMAKE_BINARY_DIR}/host-tools")
  # srl_trace is compiled for the paper's shapes with float and double, plus the app's own.
  set(_trace_scalars float=float double=double "${SRL_FW_SCALAR}=${_scalar_type}")
  foreach(_extra IN LISTS SRL_FW_EXTRA_SCALARS)
    list(APPEND _trace_scalars "${_extra}=srl::${_extra}")
  endforeach()
  srl_registry_shapes(_trace_shapes)
  list(APPEND _trace_shapes ${SRL_FW_SHAPE})
  list(REMOVE_DUPLICATES _trace_scalars)
  list(REMOVE_DUPLICATES _trace_shapes)
  list(JOIN _trace_scalars "|" _trace_scalars)
  list(JOIN _trace_shapes "|" _trace_shapes)
  ExternalProject_Add(srl_host_tools
    SOURCE_DIR "${PROJECT_SOURCE_DIR}"
    BINARY_DIR "${_host_dir}"
    LIST_SEPARATOR "|"
    CMAKE_ARGS
      -DCMAKE_BUILD_TYPE=Release
      -DSRL_BUILD_HOST=ON
      -DSRL_BUILD_TESTS=OFF
      -DSRL_BUILD_FIRMWARE=OFF
      "-DSRL_TRACE_SCALARS=${_trace_scalars}"
      "-DSRL_TRACE_SHAPES=${_trace_shapes}"
    BUILD_COMMAND "${CMAKE_COMMAND}" --build "${_host_dir}" --target srl_trace srl_cli --parallel 2
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD ON)
  if(_trace_tool STREQUAL "")
    set(_trace_tool "${_host_dir}/host/srl_trace")
  endif()
  if(_srl_tool STREQUAL "")
    set(_srl_tool "${_host_dir}/host/cli/srl")
  endif()
endif()
set(_hint "Build it (the firmware build does, in <build>/host-tools) or set SRL_HOST_TRACE_TOOL / SRL_HOST_SRL_TOOL.")

# ------------------------------------------------------------------ tests
set(_trace_args --learner ${SRL_FW_LEARNER} --scalar ${SRL_FW_SCALAR} --shape ${SRL_FW_SHAPE} --seed ${SRL_FW_SEED})

srl_add_qemu_test(NAME fw_app_synthetic_parity TARGET srl_app
  APPEND "${_synthetic}"
  STDOUT_REGEX "\nend trials=200 learned=200 rejected=0\n$"
  STDERR_REGEX "srl_app: ${SRL_FW_LEARNER}<"
  HOST_COMMAND "${_trace_tool}" ${_trace_args} --data "${_synthetic}"
  HOST_MISSING_HINT "${_hint}")

srl_add_qemu_test(NAME fw_app_malformed_data TARGET srl_app
  APPEND "${_bad}"
  EXPECT_EXIT 1
  STDERR_REGEX "malformed-${_in}x${_out}.csv: line 4, column [0-9]+: expected a number")

srl_add_qemu_test(NAME fw_app_missing_data TARGET srl_app
  APPEND "${CMAKE_CURRENT_BINARY_DIR}/data/no-such-file.csv"
  EXPECT_EXIT 2
  STDERR_REGEX "cannot open the data set .*no-such-file.csv")

# The paper's data sets, when the app's shape is one of theirs: generated by `srl dataset`
# (a test fixture), then the full run must match the host trace.
set(_paper_shape "${_in}x${_out}")
srl_registry_shapes(_ DATA _paper_shapes)
srl_registry_arms(_arms)
if(_paper_shape IN_LIST _paper_shapes)
  set(_dataset_dir "${CMAKE_CURRENT_BINARY_DIR}/datasets")
  foreach(_arm IN LISTS _arms)
    set(_csv "${_dataset_dir}/${_arm}-${_paper_shape}-run0.csv")
    add_test(NAME fw_dataset_${_arm}
      COMMAND "${_srl_tool}" dataset --arm ${_arm} --shape ${_paper_shape} --runs 1
              --trials ${SRL_FW_TEST_TRIALS} --seed ${SRL_FW_SEED} --out "${_dataset_dir}")
    set_tests_properties(fw_dataset_${_arm} PROPERTIES
      LABELS qemu FIXTURES_SETUP fw_dataset_${_arm} TIMEOUT 120)
    srl_add_qemu_test(NAME fw_app_${_arm}_parity TARGET srl_app
      APPEND "${_csv}"
      STDOUT_REGEX "\nend trials=${SRL_FW_TEST_TRIALS} learned=${SRL_FW_TEST_TRIALS} rejected=0\n$"
      HOST_COMMAND "${_trace_tool}" ${_trace_args} --data "${_csv}"
      HOST_MISSING_HINT "${_hint}")
    set_tests_properties(fw_app_${_arm}_parity PROPERTIES FIXTURES_REQUIRED fw_dataset_${_arm})
  endforeach()
endif()

# ------------------------------------------------------------------ further scalars
# SRL_FW_EXTRA_SCALARS: the same app (srl_app's sources and compile definitions, the scalar
# replaced) for more scalar types in one build, each with the synthetic and the data-set
# parity tests. Fixed-point types only (float and double are one per preset: they decide
# the FPU).
get_target_property(_app_sources srl_app SOURCES)
get_target_property(_app_defs srl_app COMPILE_DEFINITIONS)
list(FILTER _app_defs EXCLUDE REGEX "^SRL_FW_SCALAR=")
foreach(_extra IN LISTS SRL_FW_EXTRA_SCALARS)
  if(NOT _extra MATCHES "^[A-Za-z_][A-Za-z0-9_]*$" OR _extra STREQUAL "float" OR _extra STREQUAL "double"
     OR _extra STREQUAL SRL_FW_SCALAR)
    message(FATAL_ERROR "SRL_FW_EXTRA_SCALARS: '${_extra}' is not a fixed-point type name other than SRL_FW_SCALAR")
  endif()
  set(_app srl_app_${_extra})
  srl_add_firmware(${_app} ${_app_sources})
  target_link_libraries(${_app} PRIVATE srl::srl)
  target_compile_definitions(${_app} PRIVATE ${_app_defs} "SRL_FW_SCALAR=srl::${_extra}")
  set(_extra_args --learner ${SRL_FW_LEARNER} --scalar ${_extra} --shape ${SRL_FW_SHAPE} --seed ${SRL_FW_SEED})
  srl_add_qemu_test(NAME fw_app_${_extra}_synthetic_parity TARGET ${_app}
    APPEND "${_synthetic}"
    STDOUT_REGEX "\nend trials=200 learned=200 rejected=0\n$"
    STDERR_REGEX "srl_app: ${SRL_FW_LEARNER}<${_extra},"
    HOST_COMMAND "${_trace_tool}" ${_extra_args} --data "${_synthetic}"
    HOST_MISSING_HINT "${_hint}")
  if(_paper_shape MATCHES "^(3x3|6x3|6x6)$")
    foreach(_arm puma stanford)
      set(_csv "${_dataset_dir}/${_arm}-${_paper_shape}-run0.csv")
      srl_add_qemu_test(NAME fw_app_${_extra}_${_arm}_parity TARGET ${_app}
        APPEND "${_csv}"
        STDOUT_REGEX "\nend trials=${SRL_FW_TEST_TRIALS} learned=${SRL_FW_TEST_TRIALS} rejected=0\n$"
        HOST_COMMAND "${_trace_tool}" ${_extra_args} --data "${_csv}"
        HOST_MISSING_HINT "${_hint}")
      set_tests_properties(fw_app_${_extra}_${_arm}_parity PROPERTIES FIXTURES_REQUIRED fw_dataset_${_arm})
    endforeach()
  endif()
endforeach()

# ------------------------------------------------------------------ further learners
# SRL_FW_EXTRA_LEARNERS: the same app for hybrid schedules (extra_learners.def's SRL_HYBRID
# aliases, with srl::default_switch_at), each with the parity test on the Puma data set when the
# shape is a paper shape (20,000 rows: well past the switch), else on the synthetic one. srl_trace
# runs the hybrids in float only, so the app's scalar must be float.
srl_registry_hybrids(_hybrids)
set(_learner_defs ${_app_defs})
list(FILTER _learner_defs EXCLUDE REGEX "^SRL_FW_LEARNER=")
foreach(_learner IN LISTS SRL_FW_EXTRA_LEARNERS)
  if(NOT _learner IN_LIST _hybrids)
    string(REPLACE ";" ", " _hybrid_list "${_hybrids}")
    message(FATAL_ERROR "SRL_FW_EXTRA_LEARNERS: '${_learner}' is not a hybrid schedule of extra_learners.def (${_hybrid_list})")
  endif()
  if(NOT SRL_FW_SCALAR STREQUAL "float")
    message(FATAL_ERROR "SRL_FW_EXTRA_LEARNERS: the hybrid schedules are parity-tested in float only "
                        "(srl_trace), not SRL_FW_SCALAR '${SRL_FW_SCALAR}'")
  endif()
  set(_app srl_app_${_learner})
  srl_add_firmware(${_app} ${_app_sources})
  target_link_libraries(${_app} PRIVATE srl::srl)
  target_compile_definitions(${_app} PRIVATE ${_learner_defs} "SRL_FW_LEARNER=${_learner}" "SRL_FW_SCALAR=${_scalar_type}")
  set(_learner_args --learner ${_learner} --scalar ${SRL_FW_SCALAR} --shape ${SRL_FW_SHAPE} --seed ${SRL_FW_SEED})
  if(_paper_shape IN_LIST _paper_shapes)
    set(_csv "${_dataset_dir}/puma-${_paper_shape}-run0.csv")
    set(_rows ${SRL_FW_TEST_TRIALS})
  else()
    set(_csv "${_synthetic}")
    set(_rows 200)
  endif()
  srl_add_qemu_test(NAME fw_app_${_learner}_parity TARGET ${_app}
    APPEND "${_csv}"
    STDOUT_REGEX "\nend trials=${_rows} learned=${_rows} rejected=0\n$"
    STDERR_REGEX "srl_app: ${_learner}<${SRL_FW_SCALAR},"
    HOST_COMMAND "${_trace_tool}" ${_learner_args} --data "${_csv}"
    HOST_MISSING_HINT "${_hint}")
  if(_paper_shape IN_LIST _paper_shapes)
    set_tests_properties(fw_app_${_learner}_parity PROPERTIES FIXTURES_REQUIRED fw_dataset_puma)
  endif()
endforeach()

# ------------------------------------------------------------------ resume from a host checkpoint
# srl_resume (firmware/tests/resume.cpp, the app's Agent type): the host's srl_trace runs the
# first half of a data set and writes the agent's checkpoint (<srl/checkpoint.hpp>); the
# firmware reads it through semihosting, loads it and runs the second half. Its trace must
# equal, byte for byte, the host's uninterrupted run printed from the same row (srl_trace
# --from N): a checkpoint written on the host loads on this target and continues bit for bit.
# On a paper shape: the Puma data set of the parity tests (20,000 rows, resumed at 10,000);
# otherwise the synthetic one (200 rows, resumed at 100).
if(_paper_shape IN_LIST _paper_shapes)
  set(_resume_csv "${_dataset_dir}/puma-${_paper_shape}-run0.csv")
  set(_resume_rows ${SRL_FW_TEST_TRIALS})
  set(_resume_fixture fw_dataset_puma)
else()
  set(_resume_csv "${_synthetic}")
  set(_resume_rows 200)
  set(_resume_fixture "")
endif()
math(EXPR _resume_from "${_resume_rows} / 2")
math(EXPR _resume_learned "${_resume_rows} - ${_resume_from}")

# srl_add_resume_test(<scalar> <type> <suffix>): the program, the checkpoint fixture, the test.
function(srl_add_resume_test scalar type suffix)
  set(_target srl_resume${suffix})
  srl_add_firmware(${_target} "${CMAKE_CURRENT_SOURCE_DIR}/../tests/resume.cpp")
  target_link_libraries(${_target} PRIVATE srl::srl)
  target_compile_definitions(${_target} PRIVATE ${_app_defs} "SRL_FW_SCALAR=${type}")
  set(_args --learner ${SRL_FW_LEARNER} --scalar ${scalar} --shape ${SRL_FW_SHAPE} --seed ${SRL_FW_SEED})
  set(_ckpt "${CMAKE_CURRENT_BINARY_DIR}/resume/${scalar}-after-${_resume_from}.ckpt")
  file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/resume")
  add_test(NAME fw_resume${suffix}_host_checkpoint
    COMMAND "${_trace_tool}" ${_args} --data "${_resume_csv}" --trials ${_resume_from} --from ${_resume_from}
            --save-checkpoint "${_ckpt}")
  set_tests_properties(fw_resume${suffix}_host_checkpoint PROPERTIES
    LABELS qemu FIXTURES_SETUP fw_resume${suffix}_checkpoint TIMEOUT 120)
  srl_add_qemu_test(NAME fw_resume${suffix}_continues_host_run TARGET ${_target}
    APPEND "${_resume_csv} ${_ckpt} from=${_resume_from}"
    STDOUT_REGEX "\nend trials=${_resume_rows} learned=${_resume_learned} rejected=0\n$"
    STDERR_REGEX "srl_resume: ${SRL_FW_LEARNER}<${scalar},.*checkpoint after ${_resume_from} trials"
    HOST_COMMAND "${_trace_tool}" ${_args} --data "${_resume_csv}" --from ${_resume_from}
    HOST_MISSING_HINT "${_hint}")
  set_tests_properties(fw_resume${suffix}_continues_host_run PROPERTIES
    FIXTURES_REQUIRED "fw_resume${suffix}_checkpoint;${_resume_fixture}")
  if(_resume_fixture)
    set_tests_properties(fw_resume${suffix}_host_checkpoint PROPERTIES FIXTURES_REQUIRED ${_resume_fixture})
  endif()
endfunction()

srl_add_resume_test(${SRL_FW_SCALAR} ${_scalar_type} "")
foreach(_extra IN LISTS SRL_FW_EXTRA_SCALARS)
  srl_add_resume_test(${_extra} "srl::${_extra}" "_${_extra}")
endforeach()

# The checkpoint store under power cuts.
include("${CMAKE_CURRENT_SOURCE_DIR}/power_cut.cmake")
