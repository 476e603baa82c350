file(GLOB GAME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_executable(walker ${GAME_SOURCES})
# glfw: window title and input; stb: the procedural textures' noise.
target_link_libraries(walker PRIVATE engine glfw PkgConfig::STB nlohmann_json::nlohmann_json)
if(TARGET pipeline)
  # --model FILE.glb compiles through the same pipeline on the fly.
  target_link_libraries(walker PRIVATE pipeline)
  target_compile_definitions(walker PRIVATE WALKER_HAS_PIPELINE=1)
endif()
target_compile_definitions(walker PRIVATE WALKER_CONTENT_DIR="${WALKER_CONTENT_DIR}")
add_dependencies(walker content)
