# Export tests: glTF files of the paper scenes and a small forest, read back with tinygltf and compared
# with the grown trees (export_tests), then checked by the official Khronos glTF validator.
find_package(TinyGLTF 2.7 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# The export code is the sylva program's own (sylva_app).
add_executable(export_tests
  export_test_util.cpp
  export_test.cpp
  export_files_test.cpp
  texture_test.cpp
)
target_link_libraries(export_tests PRIVATE sylva_app sylva_textures TinyGLTF::TinyGLTF PkgConfig::STB GTest::gtest_main)
target_compile_definitions(export_tests PRIVATE SYLVA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(export_tests DISCOVERY_TIMEOUT 60)

# The Khronos validator (gltf-validator from npm, pinned by gltf-validator/package-lock.json and installed
# with `npm ci --prefix tests/export/gltf-validator`) on every file ExportFiles.* writes: zero errors,
# zero warnings, zero hints, and only the infos EXT_mesh_gpu_instancing causes. Skipped (exit 77) only
# when node itself is missing.
set(SYLVA_GLTF_OUT ${CMAKE_CURRENT_BINARY_DIR}/gltf)
add_test(NAME export.write_files COMMAND export_tests --gtest_filter=ExportFiles.*)
set_tests_properties(export.write_files PROPERTIES
  ENVIRONMENT "SYLVA_EXPORT_OUT=${SYLVA_GLTF_OUT}"
  FIXTURES_SETUP sylva_gltf_files
  RESOURCE_LOCK sylva_gltf_files)
add_test(NAME export.khronos_validator
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gltf-validator/run_validator.sh ${SYLVA_GLTF_OUT})
add_test(NAME export.khronos_validator_rejects_broken
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gltf-validator/run_validator.sh --expect-invalid ${SYLVA_GLTF_OUT}/broken)
set_tests_properties(export.khronos_validator export.khronos_validator_rejects_broken PROPERTIES
  FIXTURES_REQUIRED sylva_gltf_files
  RESOURCE_LOCK sylva_gltf_files
  SKIP_RETURN_CODE 77
  TIMEOUT 300
  LABELS no-sanitizer)

# The command as a user runs it: exit codes, --json, and no partial file after a failure.
if(TARGET sylva)
  add_test(NAME export.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export_cli_test.sh $<TARGET_FILE:sylva>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(export.cli PROPERTIES TIMEOUT 300)
endif()
