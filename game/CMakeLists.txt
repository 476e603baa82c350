# The demo: everything but main() is the `walker_game` library, so tests can drive a real
# WalkerGame (stalls, resize storms, a minimised surface) in-process.
file(GLOB GAME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(FILTER GAME_SOURCES EXCLUDE REGEX "/main\\.cpp$")
# The in-game panel uses Dear ImGui when it is installed (Debian: libimgui-dev); without it the
# game still builds, with the text overlay only.
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
if(NOT IMGUI_FOUND)
  list(FILTER GAME_SOURCES EXCLUDE REGEX "imgui_layer\\.(cpp|h)$")
endif()
if(NOT TARGET pipeline)
  list(FILTER GAME_SOURCES EXCLUDE REGEX "model_cache\\.(cpp|h)$")
endif()
add_library(walker_game STATIC ${GAME_SOURCES})
# glfw: window title and input; stb: the procedural textures' noise.
target_link_libraries(walker_game PUBLIC walker_core walker_content walker_animation walker_input
                                         walker_graphics walker_app glfw PkgConfig::STB nlohmann_json::nlohmann_json)
if(IMGUI_FOUND)
  target_link_libraries(walker_game PUBLIC PkgConfig::IMGUI)
  target_compile_definitions(walker_game PUBLIC WALKER_HAS_IMGUI=1)
endif()
if(TARGET pipeline)
  # --model FILE.glb compiles through the same pipeline on the fly.
  target_link_libraries(walker_game PUBLIC pipeline)
  target_compile_definitions(walker_game PUBLIC WALKER_HAS_PIPELINE=1)
endif()
target_compile_definitions(walker_game PUBLIC WALKER_CONTENT_DIR="${WALKER_CONTENT_DIR}")

add_executable(walker ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(walker PRIVATE walker_game)
add_dependencies(walker content)
install(TARGETS walker RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
