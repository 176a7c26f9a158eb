# growth: the tree growth library. Plain C++ and GLM (and oneTBB for the forest grower): never Vulkan, GLFW or ImGui.
add_library(sylva_growth STATIC
  volume.cpp
  coverage_raster.cpp
  crown_fill.cpp
  two_line.cpp
  tree_spec.cpp
  grower.cpp
  pipe_model.cpp
  branch_form.cpp
  leaves.cpp
  bark_levels.cpp
  bark_mesher.cpp
  tree_builder.cpp
  tree_hash.cpp
  forest_grower.cpp
  sketch/sketch_tree.cpp
  sketch/sketch_check.cpp
  sketch/shape_ratio.cpp
  sketch/sketch_camera.cpp
  sketch/branch_axis.cpp
  sketch/sketch_draw.cpp
  sketch/spread.cpp
  sketch/cut_stroke.cpp
  sketch/predict.cpp
  sketch/propagate.cpp
  sketch/envelope.cpp
  sketch/grow_in.cpp
  sketch/sketch_mesh.cpp
  sketch/branch_info.cpp
  sketch/sketch_hosts.cpp
  sketch/leaf_shape.cpp
)
target_include_directories(sylva_growth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sylva_growth PUBLIC glm::glm TBB::tbb)
# Bit-identical geometry between the release and sanitizer builds and across machines: no fused
# multiply-adds the compiler may or may not form.
target_compile_options(sylva_growth PRIVATE -ffp-contract=off)

add_subdirectory(scene)
