# Everything but cli/ is one library the tests link directly.
file(GLOB_RECURSE LITBENCH_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/spec/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/program/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/draw/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/target/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/image/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/measure/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sweep/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/compare/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stress/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/results/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp)

add_library(litbench_lib STATIC ${LITBENCH_LIB_SOURCES})
target_include_directories(litbench_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The commit litbench was built from goes into every results context
# (core/build_info.cpp); regenerated at every build, rewritten only on change.
set(LITBENCH_GIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/git_describe.hpp)
add_custom_target(litbench_git_describe
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${LITBENCH_GIT_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_describe.cmake
  BYPRODUCTS ${LITBENCH_GIT_HEADER}
  COMMENT "git describe")
add_dependencies(litbench_lib litbench_git_describe)
target_include_directories(litbench_lib PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(litbench_lib PUBLIC
  LITBENCH_DATA_DIR="${LITBENCH_DATA_DIR}"
  LITBENCH_VERSION="${PROJECT_VERSION}"
  GLM_FORCE_CXX17)
# The offline compilers of the static instruction mix (program/instruction_mix.hpp):
# optional, litbench says which is missing when one is.
find_program(LITBENCH_GLSLANG_VALIDATOR glslangValidator)
find_program(LITBENCH_SPIRV_OPT spirv-opt)
find_program(LITBENCH_SPIRV_DIS spirv-dis)
foreach(tool LITBENCH_GLSLANG_VALIDATOR LITBENCH_SPIRV_OPT LITBENCH_SPIRV_DIS)
  if(${tool})
    set(${tool}_PATH ${${tool}})
  else()
    set(${tool}_PATH "")
    message(STATUS "${tool} not found: no static instruction mix (glslang-tools, spirv-tools)")
  endif()
endforeach()
target_compile_definitions(litbench_lib PRIVATE
  LITBENCH_GLSLANG_VALIDATOR="${LITBENCH_GLSLANG_VALIDATOR_PATH}"
  LITBENCH_SPIRV_OPT="${LITBENCH_SPIRV_OPT_PATH}"
  LITBENCH_SPIRV_DIS="${LITBENCH_SPIRV_DIS_PATH}")
target_link_libraries(litbench_lib PUBLIC
  PkgConfig::EGL PkgConfig::EPOXY glm::glm OpenImageIO::OpenImageIO
  tomlplusplus::tomlplusplus fmt::fmt nlohmann_json::nlohmann_json
  tinyobjloader::tinyobjloader benchmark::benchmark)

# view/ needs a display and GLFW, so it lives in the executable, not the library the tests link.
file(GLOB LITBENCH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/view/*.cpp)
add_executable(litbench ${LITBENCH_CLI_SOURCES})
target_link_libraries(litbench PRIVATE litbench_lib CLI11::CLI11 glfw)
if(LITBENCH_SANITIZE)
  target_sources(litbench PRIVATE ${PROJECT_SOURCE_DIR}/tests/sanitizer/keep_libraries_loaded.cpp)
endif()
set_target_properties(litbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
