include(GoogleTest)

file(GLOB LITBENCH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(litbench_tests ${LITBENCH_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cpp ${CMAKE_CURRENT_SOURCE_DIR}/synthetic_run.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/shipped_data.cpp ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_targets.cpp)
target_include_directories(litbench_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(litbench_tests PRIVATE litbench_lib GTest::gtest GTest::gtest_main)
target_compile_definitions(litbench_tests PRIVATE
  LITBENCH_EXE="$<TARGET_FILE:litbench>"
  LITBENCH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LITBENCH_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus")
add_dependencies(litbench_tests litbench)
# One process per test: a crash or a leaked GL state stays with its test.
gtest_discover_tests(litbench_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# libFuzzer executables, one per target (docs/hardening.md): clang only.
if(LITBENCH_FUZZ)
  add_library(litbench_fuzz_targets STATIC ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_targets.cpp
              ${CMAKE_CURRENT_SOURCE_DIR}/shipped_data.cpp)
  target_include_directories(litbench_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(litbench_fuzz_targets PUBLIC litbench_lib)
  foreach(target scene variant stress obj results axis set size shard)
    add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/libfuzzer_main.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE LITBENCH_FUZZ_TARGET="${target}")
    target_link_libraries(fuzz_${target} PRIVATE litbench_fuzz_targets)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  endforeach()
endif()
