# Command tests: the sylva program as a user runs it (exit codes, output contracts, README examples).
add_test(NAME cli.commands COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.readme_examples COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_examples.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.device_choice COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/device_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.species COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/species_cli_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.ecosystem_tutorial COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ecosystem_tutorial_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.input_limits COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/input_limits_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.input_limits PROPERTIES TIMEOUT 300)
set_tests_properties(cli.commands cli.readme_examples cli.device_choice cli.species cli.ecosystem_tutorial
                     PROPERTIES TIMEOUT 300)
# The README renders on lavapipe, whose LLVM JIT leaks a few bytes LeakSanitizer cannot attribute (the
# driver is unloaded by then): Vulkan runs stay out of the sanitizer pass, like the render tests.
set_tests_properties(cli.readme_examples cli.device_choice PROPERTIES LABELS "vulkan;no-sanitizer")
# Where every writer puts its file (devices, FIFOs, folders, read-only files, links, stale temporary
# files, preset paths of a scene saved elsewhere); render's write through a link needs Vulkan.
add_test(NAME cli.write_destination COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/write_destination_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli.write_destination_render
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/write_destination_test.sh $<TARGET_FILE:sylva> --render
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.write_destination cli.write_destination_render PROPERTIES TIMEOUT 300)
set_tests_properties(cli.write_destination_render PROPERTIES LABELS "vulkan;no-sanitizer")
# Empty option values, fit's --height range, no Vulkan driver (render, bench render, and view under Xvfb,
# whose X and GLFW libraries keep LeakSanitizer out).
add_test(NAME cli.flags COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/flags_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.flags PROPERTIES TIMEOUT 300 LABELS "no-sanitizer")
# The work budget: too-big scenes refused before expansion, validate's estimate, grow's streaming (its
# memory cap is on address space, which the sanitizers reserve in bulk: no sanitizer pass).
add_test(NAME cli.work_limits COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/work_limits_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.work_limits PROPERTIES TIMEOUT 120 LABELS "no-sanitizer")
# Tiles (docs/tiles.md): the trees of all tiles are exactly the whole scene's; tiled exports.
add_test(NAME cli.tiles COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tile_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.tiles PROPERTIES TIMEOUT 300)
# The skeleton hashes of the shipped scenes (tests/scenes/skeleton_hashes.txt): moved by growth only.
add_test(NAME cli.skeleton_hashes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/skeleton_hash_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.skeleton_hashes PROPERTIES TIMEOUT 300)
