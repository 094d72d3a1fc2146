# libFuzzer harnesses (clang only; tools/test-builds.sh fuzz builds and runs them under
# AddressSanitizer and UndefinedBehaviorSanitizer, with the corpus in tests/fuzz/corpus/).
# The libraries are compiled with -fsanitize=fuzzer-no-link by that build's flags; the harnesses
# link libFuzzer's main.
function(cubemono_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tools)
endfunction()

cubemono_fuzzer(fuzz_certificate SOURCES fuzz_certificate.cpp DEPS cubemono::io)
cubemono_fuzzer(fuzz_readers SOURCES fuzz_readers.cpp DEPS cubemono::io)
# The command line is the cubemono tool's own objects (tools/CMakeLists.txt, cubemono_cli).
cubemono_fuzzer(fuzz_options SOURCES fuzz_options.cpp DEPS cubemono_cli)
