# One library per folder, each linking only the layers it uses, in the
# pipeline's order (docs/ARCHITECTURE.md). A layer's include path holds links
# to its own folder and to those of the layers it links, nothing else, so an
# #include of a folder above it (or of one it does not declare) does not
# compile: the build keeps the layering.
function(litbench_headers target scope layer)
  set(headers ${CMAKE_CURRENT_BINARY_DIR}/layers/${layer})
  file(MAKE_DIRECTORY ${headers})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${layer} ${headers}/${layer} SYMBOLIC)
  target_include_directories(${target} ${scope} ${headers})
endfunction()

function(litbench_layer layer)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LAYERS;PACKAGES")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  add_library(litbench_${layer} STATIC ${sources})
  litbench_headers(litbench_${layer} PUBLIC ${layer})
  list(TRANSFORM arg_LAYERS PREPEND litbench_)
  target_link_libraries(litbench_${layer} PUBLIC ${arg_LAYERS} ${arg_PACKAGES})
endfunction()

litbench_layer(core PACKAGES fmt::fmt nlohmann_json::nlohmann_json)
litbench_layer(gl LAYERS core PACKAGES PkgConfig::EGL PkgConfig::EPOXY)
litbench_layer(image LAYERS core PACKAGES PkgConfig::OpenImageIO)
litbench_layer(spec LAYERS core PACKAGES glm::glm tomlplusplus::tomlplusplus)
litbench_layer(program LAYERS spec gl PACKAGES glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits SPIRV-Tools-opt SPIRV-Tools)
# Debian's glslang is built without RTTI, so UBSan's vptr check, which needs
# the typeinfo of glslang's classes, cannot be linked where they are used.
if(LITBENCH_SANITIZE)
  set_source_files_properties(program/offline_compile.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
litbench_layer(scene LAYERS spec PACKAGES tinyobjloader::tinyobjloader)
litbench_layer(target LAYERS gl image)
litbench_layer(draw LAYERS program scene target)
litbench_layer(reference LAYERS draw)
litbench_layer(compare LAYERS reference)
litbench_layer(stress LAYERS compare)
litbench_layer(sweep LAYERS draw)
litbench_layer(measure LAYERS draw PACKAGES benchmark::benchmark)
litbench_layer(results LAYERS measure stress sweep)
litbench_layer(history LAYERS results PACKAGES SQLite::SQLite3)
litbench_layer(run LAYERS results)
litbench_layer(report LAYERS spec)
litbench_layer(view LAYERS measure reference PACKAGES glfw)

# The commit litbench was built from goes into every results context
# (core/build_info.cpp); regenerated at every build, rewritten only on change.
set(LITBENCH_GIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/git_describe.hpp)
add_custom_target(litbench_git_describe
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${LITBENCH_GIT_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_describe.cmake
  BYPRODUCTS ${LITBENCH_GIT_HEADER}
  COMMENT "git describe")
add_dependencies(litbench_core litbench_git_describe)
target_include_directories(litbench_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(litbench_core PUBLIC LITBENCH_VERSION="${PROJECT_VERSION}")
target_compile_definitions(litbench_spec PUBLIC LITBENCH_DATA_DIR="${LITBENCH_DATA_DIR}")
target_compile_definitions(litbench_spec PUBLIC GLM_FORCE_CXX17)
# Every layer but the CLI, for the tests and the fuzz targets.
add_library(litbench_lib INTERFACE)
target_link_libraries(litbench_lib INTERFACE litbench_run litbench_history litbench_report litbench_view)

file(GLOB LITBENCH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(litbench ${LITBENCH_CLI_SOURCES})
litbench_headers(litbench PRIVATE cli)
target_link_libraries(litbench PRIVATE litbench_run litbench_history litbench_report litbench_view CLI11::CLI11)
if(LITBENCH_SANITIZE)
  target_sources(litbench PRIVATE ${PROJECT_SOURCE_DIR}/tests/sanitizer/keep_libraries_loaded.cpp)
endif()
set_target_properties(litbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
