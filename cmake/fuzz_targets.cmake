# The fuzz targets of test/fuzz/<name>_fuzz.cpp (issue 16). Each defines
# LLVMFuzzerTestOneInput and nothing else; its inputs live in
# test/fuzz/corpus/<name>/ (seeds from the shipped files, grown by libFuzzer)
# and test/fuzz/regressions/<name>/ (every input that once failed).
#
# mptp_add_fuzz_replays(): in every build, <name>_fuzz_replay runs the target
# on each file of both folders once (test/fuzz/replay_main.cpp), as a ctest
# case, so a regression fixture fails the ordinary suite too.
# mptp_add_fuzzers(): with MPTP_FUZZ (clang), <name>_fuzz is the libFuzzer
# binary (scripts/fuzz.sh runs it).
file(GLOB MPTP_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/fuzz/*_fuzz.cpp)

function(mptp_add_fuzz_replays)
  foreach(src ${MPTP_FUZZ_SOURCES})
    get_filename_component(target ${src} NAME_WE)      # pddl_fuzz
    string(REGEX REPLACE "_fuzz$" "" name ${target})     # pddl
    add_executable(${target}_replay ${src} ${CMAKE_CURRENT_SOURCE_DIR}/test/fuzz/replay_main.cpp)
    target_compile_options(${target}_replay PRIVATE ${MPTP_WARNINGS})
    target_link_libraries(${target}_replay mptp_core)
    target_compile_definitions(${target}_replay PRIVATE MPTP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    add_dependencies(tests ${target}_replay)
    add_test(NAME fuzz_replay_${name}
      COMMAND ${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/test/fuzz/corpus/${name}
              ${CMAKE_CURRENT_SOURCE_DIR}/test/fuzz/regressions/${name}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(fuzz_replay_${name} PROPERTIES TIMEOUT 900)
  endforeach()
endfunction()

function(mptp_add_fuzzers)
  foreach(src ${MPTP_FUZZ_SOURCES})
    get_filename_component(target ${src} NAME_WE)
    add_executable(${target} ${src})
    target_compile_options(${target} PRIVATE ${MPTP_WARNINGS} -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${target} mptp_core)
    target_compile_definitions(${target} PRIVATE MPTP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()
endfunction()
