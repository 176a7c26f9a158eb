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
set_tests_properties(cli.commands cli.readme_examples cli.device_choice cli.species cli.ecosystem_tutorial
                     PROPERTIES TIMEOUT 300)
# The README renders on lavapipe, whose LLVM JIT leaks a few bytes LeakSanitizer cannot attribute (the
# driver is unloaded by then): Vulkan runs stay out of the sanitizer pass, like the render tests.
set_tests_properties(cli.readme_examples cli.device_choice PROPERTIES LABELS "vulkan;no-sanitizer")
# The work budget: too-big scenes refused before expansion, validate's estimate, grow's streaming (its
# memory cap is on address space, which the sanitizers reserve in bulk: no sanitizer pass).
add_test(NAME cli.work_limits COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/work_limits_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.work_limits PROPERTIES TIMEOUT 120 LABELS "no-sanitizer")
