# The sketch model (growth/sketch/): ShapeRatio, the thesis's figures as replay scripts, the scene format's
# sketched trees and the mesh cache, growth volumes on a sketched tree.
add_executable(sketch_tests shape_ratio_test.cpp figures_test.cpp sketch_format_test.cpp
  both_methods_test.cpp leaf_shape_test.cpp)
target_link_libraries(sketch_tests PRIVATE sylva_scene GTest::gtest_main)
target_compile_definitions(sketch_tests PRIVATE SYLVA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(sketch_tests PRIVATE -ffp-contract=off)
gtest_discover_tests(sketch_tests DISCOVERY_TIMEOUT 60)
