cmake_minimum_required(VERSION 3.22)  # Ubuntu 22.04's; docs/setup.md
project(litbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# Every dependency is a Debian package; nothing is downloaded or vendored.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
# OpenImageIO through its pkg-config file: Debian 12's CMake export also
# imports the command-line tools (iconvert, iv, ...) and stops at configure
# when openimageio-tools, which pulls in Qt 5 for its viewer, is not installed
# (docs/setup.md). The .pc file names just the two libraries.
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO>=2.4)
find_package(benchmark REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(SQLite3 REQUIRED)
# The static instruction mix compiles GLSL offline in-process (program/offline_compile.hpp).
# glslang's CMake files name SPIRV-Tools' targets and Threads::Threads, so those come first;
# they also import glslangValidator and spirv-remap, so glslang-tools is a main-job package.
find_package(Threads REQUIRED)
find_package(SPIRV-Tools REQUIRED)
find_package(SPIRV-Tools-opt REQUIRED)
find_package(glslang REQUIRED)

# Designated initialisers leave members at their defaults on purpose; GCC 12's
# -Wextra would flag every one of them.
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)

# Hardening builds (docs/hardening.md); both off in the normal build.
option(LITBENCH_SANITIZE "build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LITBENCH_FUZZ "build the libFuzzer targets tests/fuzz (needs clang)" OFF)
if(LITBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LITBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LITBENCH_FUZZ needs clang: cmake -DCMAKE_CXX_COMPILER=clang++ ...")
  endif()
  # Coverage for libFuzzer in every object; only the fuzz executables link its main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Shaders and variant files are read at run time from the source tree unless
# --data or LITBENCH_DATA points elsewhere.
set(LITBENCH_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(bench)

include(CTest)
# The main job configures with -DBUILD_TESTING=OFF and needs no GoogleTest.
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
