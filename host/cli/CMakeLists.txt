# SPDX-License-Identifier: MIT
# The `srl` command-line tool. Subcommands live in cmd_<name>.cpp, declared in commands.hpp.
add_executable(srl_cli
  main.cpp
  cmd_dataset.cpp
  cmd_replicate.cpp
  cmd_study.cpp
  cmd_accuracy.cpp
  cmd_study_precision.cpp
  lock.cpp
  run_common.cpp)
set_target_properties(srl_cli PROPERTIES OUTPUT_NAME srl)
target_link_libraries(srl_cli PRIVATE srl::srl srl_host_data srl_host_experiment CLI11::CLI11
  nlohmann_json::nlohmann_json Threads::Threads srl_warnings)
# The report script is found in the source tree when run from a build, else in <prefix>/share/srl.
execute_process(COMMAND git -C "${PROJECT_SOURCE_DIR}" rev-parse HEAD
  OUTPUT_VARIABLE SRL_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
# The revision goes into every manifest.json: re-configure when HEAD moves (a commit, a
# checkout), so a build never reports the revision it was configured at instead of its own.
execute_process(COMMAND git -C "${PROJECT_SOURCE_DIR}" rev-parse --absolute-git-dir
  OUTPUT_VARIABLE _srl_git_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git -C "${PROJECT_SOURCE_DIR}" symbolic-ref -q HEAD
  OUTPUT_VARIABLE _srl_git_ref OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
foreach(_srl_git_file "${_srl_git_dir}/HEAD" "${_srl_git_dir}/${_srl_git_ref}" "${_srl_git_dir}/packed-refs")
  if(_srl_git_dir AND EXISTS "${_srl_git_file}" AND NOT IS_DIRECTORY "${_srl_git_file}")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_srl_git_file}")
  endif()
endforeach()
target_compile_definitions(srl_cli PRIVATE SRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SRL_GIT_REVISION="${SRL_GIT_REVISION}")
if(SRL_INSTALL)
  # The report reads the registry and the paper's Table 1 beside itself when installed (registry.py).
  install(FILES
    ${PROJECT_SOURCE_DIR}/host/experiment/report.py
    ${PROJECT_SOURCE_DIR}/host/experiment/study.py
    ${PROJECT_SOURCE_DIR}/host/experiment/precision.py
    ${PROJECT_SOURCE_DIR}/host/experiment/registry.py
    ${PROJECT_SOURCE_DIR}/host/experiment/paper_table1.csv
    ${PROJECT_SOURCE_DIR}/include/srl/learners.def
    ${PROJECT_SOURCE_DIR}/host/data/include/srl/host/datasets.def
    ${PROJECT_SOURCE_DIR}/host/experiment/include/srl/host/scalars.def
    ${PROJECT_SOURCE_DIR}/host/experiment/include/srl/host/extra_learners.def
    DESTINATION ${CMAKE_INSTALL_DATADIR}/srl OPTIONAL)
  install(TARGETS srl_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
