# Run at build time (cmake -P): writes the source revision the binaries are built from into
# OUTPUT, a C++ file, rewriting it only when the revision changed, so a bench records the
# revision of the binary that ran it, not of the source tree at run time.
# Inputs: SOURCE_DIR (the checkout), OUTPUT (the file to write).
execute_process(
  COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12
  OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE status ERROR_QUIET)
if(NOT status EQUAL 0 OR revision STREQUAL "")
  set(revision "unknown (no git checkout at ${SOURCE_DIR})")
endif()
set(text "// Generated at build time by cmake/C3toRevision.cmake.\nnamespace c3to::bench {\nextern const char* const kBuildRevision = R\"c3to(${revision})c3to\";\n}  // namespace c3to::bench\n")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
