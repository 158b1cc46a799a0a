include(GoogleTest)

file(GLOB LITBENCH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(litbench_tests ${LITBENCH_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cpp)
target_link_libraries(litbench_tests PRIVATE litbench_lib GTest::gtest GTest::gtest_main)
target_compile_definitions(litbench_tests PRIVATE
  LITBENCH_EXE="$<TARGET_FILE:litbench>"
  LITBENCH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(litbench_tests litbench)
# One process per test: a crash or a leaked GL state stays with its test.
gtest_discover_tests(litbench_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
