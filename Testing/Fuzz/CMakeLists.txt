# Fuzz harnesses of the VTK-free core (README, "Fuzzing"): the extraction from raw surface data, and the
# LP reader. Always built: replay-<harness>, a plain main() that ctest runs on the committed seed corpus
# and on every saved crash (corpus/<harness>/, regressions/<harness>/), in every configuration (also
# under the sanitizers). With POLYCUBE_FUZZ (clang; scripts/fuzz.sh): fuzz-<harness>, the libFuzzer binary.
set(polycube_fuzz_harnesses SurfaceExtraction LPReader)
foreach(harness IN LISTS polycube_fuzz_harnesses)
  add_executable(replay-${harness} Fuzz${harness}.cxx FuzzReplay.cxx)
  target_link_libraries(replay-${harness} PRIVATE PolycubeBase)
  add_test(NAME fuzz_replay.${harness}
    COMMAND replay-${harness} "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${harness}"
      "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${harness}")
  set_tests_properties(fuzz_replay.${harness} PROPERTIES LABELS "cxx;fuzz" TIMEOUT 600)
  if(POLYCUBE_FUZZ)
    add_executable(fuzz-${harness} Fuzz${harness}.cxx)
    target_link_libraries(fuzz-${harness} PRIVATE PolycubeBase)
    target_link_options(fuzz-${harness} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
