# SPDX-License-Identifier: MIT
# libFuzzer targets (SRL_BUILD_FUZZ=ON, clang only; see the `fuzz` presets).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SRL_BUILD_FUZZ needs clang for libFuzzer (configure with -DCMAKE_CXX_COMPILER=clang++, "
                      "or use the 'fuzz' preset); the compiler is ${CMAKE_CXX_COMPILER_ID}")
endif()

# 20 s each in the test command (a regression guard; the long runs of docs/RELIABILITY.md take -DSRL_FUZZ_SECONDS=N).
set(SRL_FUZZ_SECONDS 20 CACHE STRING "How long each fuzz test runs (libFuzzer -max_total_time)")
set(_srl_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# A copy of srl_host_data compiled with coverage and sanitizer instrumentation, so the fuzzer
# sees inside the loader while the ordinary library stays uninstrumented.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)  # imported targets are per directory
get_target_property(_srl_data_dir srl_host_data SOURCE_DIR)
get_target_property(_srl_data_sources srl_host_data SOURCES)
list(TRANSFORM _srl_data_sources PREPEND "${_srl_data_dir}/")
add_library(srl_host_data_fuzz STATIC ${_srl_data_sources})
target_include_directories(srl_host_data_fuzz PUBLIC ${_srl_data_dir}/include)
target_compile_features(srl_host_data_fuzz PUBLIC cxx_std_17)
target_link_libraries(srl_host_data_fuzz PUBLIC Eigen3::Eigen PRIVATE srl_warnings)
target_compile_options(srl_host_data_fuzz PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=all -fno-omit-frame-pointer)

add_executable(fuzz_loader fuzz_loader.cpp)
target_link_libraries(fuzz_loader PRIVATE srl_host_data_fuzz srl_warnings)
target_compile_options(fuzz_loader PRIVATE ${_srl_fuzz_flags})
target_link_options(fuzz_loader PRIVATE ${_srl_fuzz_flags})

# A bounded run: new inputs go to a corpus in the build tree; the seed corpus (valid and
# invalid CSVs) in the source tree is only read.
set(_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus-loader)
file(MAKE_DIRECTORY ${_corpus})
add_test(NAME fuzz:loader
  COMMAND fuzz_loader -max_total_time=${SRL_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
          ${_corpus} ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
math(EXPR _timeout "${SRL_FUZZ_SECONDS} + 120")
set_tests_properties(fuzz:loader PROPERTIES LABELS fuzz TIMEOUT ${_timeout})

# load_checkpoint in the four scalars and the six learners (fuzz_checkpoint.cpp): the core only,
# header-only, so the target itself carries the instrumentation. Run beside fuzz:loader (the
# fuzz test preset runs two tests at a time), for as long.
add_executable(fuzz_checkpoint fuzz_checkpoint.cpp)
target_link_libraries(fuzz_checkpoint PRIVATE srl::srl srl_warnings)
target_compile_options(fuzz_checkpoint PRIVATE ${_srl_fuzz_flags} -ffp-contract=off)
target_link_options(fuzz_checkpoint PRIVATE ${_srl_fuzz_flags})
set(_corpus_ckpt ${CMAKE_CURRENT_BINARY_DIR}/corpus-checkpoint)
file(MAKE_DIRECTORY ${_corpus_ckpt})
add_test(NAME fuzz:checkpoint
  COMMAND fuzz_checkpoint -max_total_time=${SRL_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
          ${_corpus_ckpt} ${CMAKE_CURRENT_SOURCE_DIR}/corpus-checkpoint)
set_tests_properties(fuzz:checkpoint PROPERTIES LABELS fuzz TIMEOUT ${_timeout} ENVIRONMENT "SRL_FUZZ_STATS=1")
# The generator of that seed corpus (not part of the test; see its header).
add_executable(make_checkpoint_corpus EXCLUDE_FROM_ALL make_checkpoint_corpus.cpp)
target_link_libraries(make_checkpoint_corpus PRIVATE srl::srl srl_warnings)
target_compile_options(make_checkpoint_corpus PRIVATE -ffp-contract=off)
