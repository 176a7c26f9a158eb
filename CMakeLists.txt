cmake_minimum_required(VERSION 3.25)
project(sylva VERSION 0.1.0 LANGUAGES CXX)

# Build outputs live in a build folder, never beside the sources.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "Configure Sylva into a build folder: cmake -S . -B build/release")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SYLVA_WERROR "Treat warnings as errors (CI)" OFF)
option(SYLVA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SYLVA_BUILD_TESTS "Build the unit tests" ON)
option(SYLVA_FUZZ "Build only the growth and scene libraries and the libFuzzer targets (clang; docs/fuzzing.md)" OFF)

add_compile_options(-Wall -Wextra -Wshadow)
if(SYLVA_WERROR)
  add_compile_options(-Werror)
endif()
# GLM settings must agree across every translation unit, so they are set once here.
add_compile_definitions(GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
if(SYLVA_SANITIZE OR SYLVA_FUZZ)
  # -O1 with line tables only: about half the compile time of RelWithDebInfo's -O2 -g, and the sanitizers'
  # stack traces still name file and line. The sanitizer and fuzz builds are the longest steps of the
  # test command.
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
endif()
if(SYLVA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SYLVA_FUZZ)
  # Coverage for libFuzzer in every library; the targets link its driver (-fsanitize=fuzzer).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(TBB 2021 CONFIG REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

add_subdirectory(growth)
if(SYLVA_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(tools)

if(SYLVA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
