# sylva_textures: procedural leaf and bark textures and PNG encoding. CPU only: never Vulkan, GLFW or growth/.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(sylva_textures STATIC
  texture_gen.cpp
)
target_include_directories(sylva_textures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
# libstb already holds stb_image_write's implementation; only its header is needed here.
target_link_libraries(sylva_textures PRIVATE PkgConfig::STB)
# The same pixels with every compiler setting: no fused multiply-adds the compiler may or may not form.
target_compile_options(sylva_textures PRIVATE -ffp-contract=off)
