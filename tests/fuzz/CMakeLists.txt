# libFuzzer harnesses (issue 12), built by the `asan` preset (clang-14, VTP_FUZZ=ON) with
# AddressSanitizer and UBSan. `tests/fuzz/smoke.sh BUILD_DIR` runs each for a bounded
# number of executions from its seed corpus (datasets/, tests/); CI runs it.
foreach(harness roadmap scenario predicate png mesh screenshot_text)
  add_executable(vtp_fuzz_${harness} fuzz_${harness}.cpp)
  target_link_libraries(vtp_fuzz_${harness} PRIVATE vtp::core vtp_warnings)
  target_compile_options(vtp_fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(vtp_fuzz_${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
