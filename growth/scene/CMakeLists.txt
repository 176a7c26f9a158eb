# sylva_scene: the scene format (load, validate, save), terrain, scatter and expansion into growth specs.
# nlohmann-json stays private and inside the reading and writing files (json_strict.cpp, the loader's *_read.cpp, scene_save.cpp, ...).
add_library(sylva_scene STATIC
  scene.cpp
  look.cpp
  json_strict.cpp
  bounded_read.cpp
  growth_param_table.cpp
  growth_param_json.cpp
  species_read.cpp
  tree_read.cpp
  sketch_read.cpp
  sketch_save.cpp
  scene_read.cpp
  file_check.cpp
  scene_load.cpp
  work_estimate.cpp
  scene_save.cpp
  atomic_file.cpp
  preset_path.cpp
  terrain.cpp
  terrain_field.cpp
  terrain_json.cpp
  scatter.cpp
  understory.cpp
  understory_json.cpp
  expand.cpp
  tile.cpp
  edit_command.cpp
  terrain_commands.cpp
  look_commands.cpp
  species_commands.cpp
  species_preset.cpp
  understory_commands.cpp
  weather_json.cpp
  weather_commands.cpp
  edit_history.cpp
  command_json.cpp
  scatter_plan.cpp
  swath.cpp
  placement_rules.cpp
  paint.cpp
  paint_read.cpp
  paint_save.cpp
  brush_commands.cpp
  # the window's recovery file (sylva view's autosave)
  recovery_file.cpp
  unsaved_edits.cpp
)
target_link_libraries(sylva_scene
  PUBLIC sylva_growth
  PRIVATE nlohmann_json::nlohmann_json
)
# Terrain heights and scatter positions must not depend on whether the compiler fused multiply-adds.
target_compile_options(sylva_scene PRIVATE -ffp-contract=off)
