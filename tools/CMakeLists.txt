# tools: the app layer that joins growth and the engine into the sylva program. Everything but main.cpp
# is the sylva_app library, so tests can drive the same code the program runs.
find_package(TinyGLTF 2.7 CONFIG REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# libstb already holds stb_image's implementation (sylva fit reads photos): only its header is needed.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_library(sylva_app STATIC
  cli/cli_args.cpp
  cli/command_table.cpp
  cli/grow_report.cpp
  cli/cmd_grow.cpp
  cli/tile_option.cpp
  cli/cmd_validate.cpp
  cli/cmd_replay.cpp
  cli/cmd_species.cpp
  grown/grown_scene.cpp
  grown/render_scene.cpp
  grown/ground_cover.cpp
  grown/tuft_mesh.cpp
  grown/terrain_mesh.cpp
  grown/ground_shade.cpp
  grown/volume_edits.cpp
  grown/live_forest.cpp
  render/render_session.cpp
  render/cmd_render.cpp
  export/gltf_export.cpp
  export/grown_export.cpp
  export/cmd_export.cpp
  inspect/cmd_inspect.cpp
  inspect/inspect_fill.cpp
  fit/silhouette.cpp
  fit/volume_fit.cpp
  fit/cmd_fit.cpp
  bench/bench_stats.cpp
  bench/process_usage.cpp
  bench/bench_scene.cpp
  bench/bench_grow.cpp
  bench/bench_forest.cpp
  bench/bench_edit.cpp
  bench/bench_render.cpp
  bench/bench_sketch.cpp
  bench/bench_species.cpp
  bench/bench_brush.cpp
  bench/cmd_bench.cpp
  view/camera.cpp
  view/picking.cpp
  view/overlays.cpp
  view/scene_panel.cpp
  view/edit_panel.cpp
  view/select_tool.cpp
  view/volume_tool.cpp
  view/sketch_tool.cpp
  view/ground_pick.cpp
  view/ecosystem_tool.cpp
  view/weather_panel.cpp
  view/species_panel.cpp
  view/keyboard.cpp
  view/key_bindings.cpp
  view/reference_photo.cpp
  view/export_job.cpp
  view/grow_progress.cpp
  view/status_toast.cpp
  view/recovery_slot.cpp
  view/autosave.cpp
  view/window_recovery.cpp
  view/recovery_prompt.cpp
  view/view_app.cpp
  view/cmd_view.cpp
)
target_include_directories(sylva_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sylva_app
  PUBLIC sylva_growth sylva_scene sylva_engine sylva_window sylva_textures TBB::tbb
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json glfw PkgConfig::IMGUI PkgConfig::STB)
target_compile_definitions(sylva_app PRIVATE SYLVA_VERSION="${PROJECT_VERSION}" SYLVA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(sylva main.cpp)
target_link_libraries(sylva PRIVATE sylva_app)
target_compile_definitions(sylva PRIVATE SYLVA_VERSION="${PROJECT_VERSION}" SYLVA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
