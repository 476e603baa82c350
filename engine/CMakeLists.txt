# The runtime library. Sources are globbed per module so new files join the build on reconfigure.
file(GLOB_RECURSE ENGINE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

walker_embed_shaders(${CMAKE_BINARY_DIR}/generated/embedded_shaders.cpp ${PROJECT_SOURCE_DIR}/shaders)

add_library(engine STATIC ${ENGINE_SOURCES} ${CMAKE_BINARY_DIR}/generated/embedded_shaders.cpp)
target_include_directories(engine PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(engine PUBLIC GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(engine
  PUBLIC glm::glm Threads::Threads
  PRIVATE glfw OpenGL::EGL PkgConfig::STB ZLIB::ZLIB meshoptimizer::meshoptimizer ${CMAKE_DL_LIBS})
