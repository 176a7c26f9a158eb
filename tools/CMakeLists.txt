# tools: the app layer that joins growth and the engine into the sylva program. Everything but main.cpp
# is the sylva_app library, so tests can drive the same code the program runs.
find_package(TinyGLTF 2.7 CONFIG REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# libstb already holds stb_image's implementation (sylva fit reads photos): only its header is needed.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_library(sylva_app STATIC
  cli_args.cpp
  bench_stats.cpp
  grow_report.cpp
  grown_scene.cpp
  render_scene.cpp
  terrain_mesh.cpp
  gltf_export.cpp
  cmd_grow.cpp
  cmd_bench.cpp
  cmd_validate.cpp
  cmd_render.cpp
  cmd_export.cpp
  cmd_replay.cpp
  cmd_fit.cpp
  silhouette.cpp
  volume_fit.cpp
  cmd_bench_forest.cpp
  view_camera.cpp
  view_edit_panel.cpp
  view_volume_tool.cpp
  view_handles.cpp
  volume_edits.cpp
  live_forest.cpp
  cmd_view.cpp
)
target_include_directories(sylva_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sylva_app
  PUBLIC sylva_growth sylva_scene sylva_engine sylva_window sylva_textures TBB::tbb
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json glfw PkgConfig::IMGUI PkgConfig::STB)
target_compile_definitions(sylva_app PRIVATE SYLVA_VERSION="${PROJECT_VERSION}" SYLVA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(sylva main.cpp)
target_link_libraries(sylva PRIVATE sylva_app)
target_compile_definitions(sylva PRIVATE SYLVA_VERSION="${PROJECT_VERSION}" SYLVA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
