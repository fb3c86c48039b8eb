# A bounded libFuzzer run over the point-cloud and path readers (scripts/fuzz.sh), when clang is
# installed. The first run compiles the fuzz targets (about a minute); later runs reuse them.
find_program(C3TO_CLANGXX clang++)
if(C3TO_CLANGXX AND NOT C3TO_SANITIZE)
  add_test(NAME fuzz_readers COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh --seconds 4 --out ${CMAKE_BINARY_DIR}/fuzz)
  set_tests_properties(fuzz_readers PROPERTIES TIMEOUT 900 FIXTURES_SETUP fuzz_corpora)
  # The corpora the fuzzers kept, through the command line (c3to info, a scenario's path file).
  add_test(NAME fuzz.corpora_through_cli
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpora_through_cli.sh $<TARGET_FILE:c3to> ${CMAKE_BINARY_DIR}/fuzz)
  set_tests_properties(fuzz.corpora_through_cli PROPERTIES TIMEOUT 900 FIXTURES_REQUIRED fuzz_corpora)
endif()
