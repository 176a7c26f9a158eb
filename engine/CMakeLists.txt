# engine: the Vulkan renderer. It draws plain mesh and instance data (render_types.h) and never
# includes growth/; tools/ converts grown trees into that data.
add_subdirectory(textures)

find_package(Vulkan REQUIRED)
add_library(sylva_engine STATIC
  vk/vk_check.cpp
  vk/device_choice.cpp
  vk/device.cpp
  vk/resources.cpp
  vk/pipeline.cpp
  vk/rendering.cpp
  renderer.cpp
  renderer_frame.cpp
  renderer_arenas.cpp
  renderer_impostors.cpp
  renderer_pipelines.cpp
  lod.cpp
  tree_look.cpp
  sky_model.cpp
  headless.cpp
)
target_include_directories(sylva_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(meshoptimizer REQUIRED)
find_package(TBB 2021 CONFIG REQUIRED)
target_link_libraries(sylva_engine PUBLIC Vulkan::Vulkan glm::glm PRIVATE sylva_textures sylva_shaders
                      meshoptimizer::meshoptimizer TBB::tbb)
# VK_CHECK's messages name the file from the repository's root (vk/vk_check.cpp).
set_source_files_properties(vk/vk_check.cpp PROPERTIES COMPILE_DEFINITIONS SYLVA_SOURCE_PREFIX="${PROJECT_SOURCE_DIR}/")
# Vulkan structs are written `VkFooInfo info{VK_STRUCTURE_TYPE_FOO_INFO};`, zeroing the rest on purpose.
target_compile_options(sylva_engine PRIVATE -Wno-missing-field-initializers)

# The windowed front end: GLFW, the swapchain and Dear ImGui (its GLFW and Vulkan backends are in
# Debian's libimgui.a).
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(sylva_window STATIC
  window/swapchain.cpp
  window/window.cpp
)
target_include_directories(sylva_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sylva_window PUBLIC sylva_engine PRIVATE glfw PkgConfig::IMGUI)
target_compile_options(sylva_window PRIVATE -Wno-missing-field-initializers)
