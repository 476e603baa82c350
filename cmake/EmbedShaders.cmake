# Embeds every file of shaders/ into the engine as a string table, so executables never look for
# shader files at run time. The generated file is rebuilt whenever a shader changes.
function(walker_embed_shaders OUTPUT SHADER_DIR)
  file(GLOB SHADER_FILES CONFIGURE_DEPENDS ${SHADER_DIR}/*.vert ${SHADER_DIR}/*.frag ${SHADER_DIR}/*.glsl)
  add_custom_command(
    OUTPUT ${OUTPUT}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${OUTPUT} -DSHADER_DIR=${SHADER_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
    DEPENDS ${SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
    COMMENT "Embedding shaders")
endfunction()
