# Offline tools. Only this folder links tinygltf and Assimp: the engine reads the compiled output.

# The content pipeline: importer -> raw tree -> AnimatedModelProcessor -> type writers.
file(GLOB PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.h)
if(PIPELINE_SOURCES)
  add_library(pipeline STATIC ${PIPELINE_SOURCES})
  target_link_libraries(pipeline PUBLIC engine TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json assimp::assimp PRIVATE PkgConfig::STB ZLIB::ZLIB)
endif()

file(GLOB CONTENTC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/contentc/*.cpp)
if(CONTENTC_SOURCES)
  add_executable(contentc ${CONTENTC_SOURCES})
  target_link_libraries(contentc PRIVATE pipeline)
endif()

# The generator of the project's own default character.
file(GLOB HEROGEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/herogen/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/herogen/*.h)
if(HEROGEN_SOURCES)
  add_executable(herogen ${HEROGEN_SOURCES})
  target_link_libraries(herogen PRIVATE TinyGLTF::TinyGLTF glm::glm PkgConfig::STB)
endif()
