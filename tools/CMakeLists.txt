# Offline tools. Only this folder links tinygltf and Assimp: the engine reads the compiled output.

# The content pipeline: importer -> raw tree -> AnimatedModelProcessor -> type writers.
file(GLOB PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.h)
if(PIPELINE_SOURCES)
  add_library(pipeline STATIC ${PIPELINE_SOURCES})
  # Content, and animation for key reduction (which measures with the runtime's own sampler and
  # pose jobs): the pipeline writes what the runtime reads and needs no GL.
  target_link_libraries(pipeline PUBLIC walker_content TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json assimp::assimp PRIVATE walker_core walker_animation meshoptimizer::meshoptimizer PkgConfig::STB ZLIB::ZLIB)
endif()

# Pictures and reports of posed models (contact sheets, pose reports) for contentc and the tests;
# the game never uses them, so they stay out of the runtime.
file(GLOB INSPECT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/inspect/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/inspect/*.h)
add_library(inspect STATIC ${INSPECT_SOURCES})
target_link_libraries(inspect PUBLIC walker_content walker_animation walker_graphics)

file(GLOB CONTENTC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/contentc/*.cpp)
if(CONTENTC_SOURCES)
  add_executable(contentc ${CONTENTC_SOURCES})
  target_link_libraries(contentc PRIVATE pipeline inspect walker_content walker_animation walker_graphics)
  install(TARGETS contentc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# The generator of the project's own default character.
file(GLOB HEROGEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/herogen/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/herogen/*.h)
if(HEROGEN_SOURCES)
  add_executable(herogen ${HEROGEN_SOURCES})
  target_link_libraries(herogen PRIVATE TinyGLTF::TinyGLTF glm::glm PkgConfig::STB)
endif()
