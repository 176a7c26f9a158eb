# Shaders: every name.stage.glsl compiled to SPIR-V at build time by glslangValidator, written as a C
# header (name_stage.spv.h, an array kSpirv_name_stage) into the build folder and embedded in the engine,
# so sylva runs from any folder. Depfiles track the #included files: interop.h and the .glsl files
# without a stage in their names (common, sky, leaf_card, leaf_blade, bark_varyings, material, season, ground).
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

set(SYLVA_SHADER_SOURCES
  bark.vert.glsl bark.frag.glsl
  leaf.vert.glsl leaf.frag.glsl leaf_shadow.vert.glsl leaf_shadow.frag.glsl
  terrain.vert.glsl terrain.frag.glsl
  sky.vert.glsl sky.frag.glsl
  impostor.vert.glsl impostor.frag.glsl
  backdrop.vert.glsl backdrop.frag.glsl
  lines.vert.glsl lines.frag.glsl
)
set(SYLVA_SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/spirv)
file(MAKE_DIRECTORY ${SYLVA_SHADER_OUT})

set(outputs)
foreach(source ${SYLVA_SHADER_SOURCES})
  string(REGEX MATCH "^([a-z_]+)\\.([a-z]+)\\.glsl$" matched ${source})
  set(name ${CMAKE_MATCH_1})
  set(stage ${CMAKE_MATCH_2})
  set(out ${SYLVA_SHADER_OUT}/${name}_${stage}.spv.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 -S ${stage} -I${CMAKE_CURRENT_SOURCE_DIR}
            --vn kSpirv_${name}_${stage} --depfile ${out}.d -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    MAIN_DEPENDENCY ${source}
    DEPFILE ${out}.d
    COMMENT "glslang ${source}"
    VERBATIM)
  list(APPEND outputs ${out})
endforeach()

add_custom_target(sylva_shader_spirv DEPENDS ${outputs})
add_library(sylva_shaders INTERFACE)
add_dependencies(sylva_shaders sylva_shader_spirv)
target_include_directories(sylva_shaders INTERFACE ${SYLVA_SHADER_OUT} ${CMAKE_CURRENT_SOURCE_DIR})
