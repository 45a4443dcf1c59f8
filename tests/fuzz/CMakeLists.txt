# Fuzzing of the dictionary readers (see README.md). With clang the target is a libFuzzer
# binary (fuzzDictionaryLibFuzzer) for long runs by hand; with any compiler the same target
# is built around FuzzDriver.cpp as fuzzDictionary, whose bounded, seeded run is the ctest
# with label `fuzz`.
add_executable(fuzzDictionary fuzzDictionary.cpp FuzzDriver.cpp)
target_link_libraries(fuzzDictionary PRIVATE marea marea_warnings)

add_test(NAME fuzzDictionary
         COMMAND fuzzDictionary -runs 4000 -max_total_time 60 ${CMAKE_CURRENT_SOURCE_DIR}/corpus
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(fuzzDictionary PROPERTIES LABELS fuzz TIMEOUT 300)

if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(fuzzDictionaryLibFuzzer fuzzDictionary.cpp)
  target_link_libraries(fuzzDictionaryLibFuzzer PRIVATE marea marea_warnings)
  target_compile_options(fuzzDictionaryLibFuzzer PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(fuzzDictionaryLibFuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
