# tools: the app layer that joins growth (and later the engine) into the sylva program.
add_executable(sylva
  main.cpp
  cli_args.cpp
  grow_report.cpp
  cmd_grow.cpp
  cmd_bench.cpp
  cmd_validate.cpp # scene helper: add sources here
)
target_link_libraries(sylva PRIVATE sylva_growth sylva_scene TBB::tbb)
target_compile_definitions(sylva PRIVATE SYLVA_VERSION="${PROJECT_VERSION}" SYLVA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
