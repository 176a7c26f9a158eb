# libFuzzer targets (docs/fuzzing.md): configured only in the fuzz build (tools/build.sh fuzz, clang,
# SYLVA_FUZZ=ON), where the libraries are built with -fsanitize=fuzzer-no-link,address,undefined.
add_library(sylva_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(sylva_fuzz_support PUBLIC sylva_scene PRIVATE nlohmann_json::nlohmann_json)
# The targets read the shipped scenes and presets they start from in the source folder.
target_compile_definitions(sylva_fuzz_support PUBLIC SYLVA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(name scene_fuzz species_fuzz script_fuzz edit_fuzz)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE sylva_fuzz_support)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
