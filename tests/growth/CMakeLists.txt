add_executable(growth_tests
  rng_test.cpp
  volume_test.cpp
  two_line_test.cpp
  grower_test.cpp
  shape_test.cpp
  bark_levels_test.cpp
  bark_mesher_test.cpp
  vertex_codec_test.cpp
  leaves_test.cpp
  pipe_model_test.cpp
  branch_form_test.cpp
  determinism_test.cpp
  seed_branch_test.cpp
  stream_test.cpp
  crown_fill_test.cpp
)
target_link_libraries(growth_tests PRIVATE sylva_growth TBB::tbb GTest::gtest_main)
# growth's own FP contract, so tests that recompute geometry agree with the library bit for bit.
target_compile_options(growth_tests PRIVATE -ffp-contract=off)
gtest_discover_tests(growth_tests DISCOVERY_TIMEOUT 60)
