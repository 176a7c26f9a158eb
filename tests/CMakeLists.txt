find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(growth)
add_subdirectory(scene)
add_subdirectory(cli)
add_subdirectory(bench)
