# libFuzzer harnesses, one per reader of a user's file (docs/robustness.md). Built by the
# `sanitize` preset (clang, AddressSanitizer and UndefinedBehaviorSanitizer, the library
# compiled with -fsanitize=fuzzer-no-link); scripts/fuzz.sh runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FLAIL_BUILD_FUZZ needs clang (libFuzzer): configure with the sanitize preset")
endif()
foreach(harness scenario campaign stl checkpoint template csv repose)
  add_executable(fuzz_${harness} fuzz_${harness}.cpp)
  target_link_libraries(fuzz_${harness} PRIVATE flail_calib flail_core flail_warnings)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE flail_core flail_warnings)
