# The runtime: one static library per module (folder), target walker_NAME, alias walker::NAME.
# A module links only modules earlier in WALKER_MODULE_ORDER (docs/ARCHITECTURE.md says why each
# sits where it does); PUBLIC when its headers include the other module, PRIVATE when only its
# sources do. tests/cli/include_layers.py holds every #include to these links.
set(WALKER_MODULE_ORDER core content animation input graphics app)
set(WALKER_MODULE_ORDER ${WALKER_MODULE_ORDER} PARENT_SCOPE)

walker_embed_shaders(${CMAKE_BINARY_DIR}/generated/embedded_shaders.cpp ${PROJECT_SOURCE_DIR}/shaders)

# walker_module(NAME [SOURCES extra...] [PUBLIC libs...] [PRIVATE libs...])
function(walker_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  # Globbed per module so new files join the build on reconfigure.
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.h)
  add_library(walker_${name} STATIC ${sources} ${ARG_SOURCES})
  add_library(walker::${name} ALIAS walker_${name})
  set_target_properties(walker_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(walker_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                   $<INSTALL_INTERFACE:include>)
  target_link_libraries(walker_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
endfunction()

# The loop's parts that need nothing: time, fixed steps, components, services, frame statistics.
walker_module(core)
# The content types, their binary format and readers, images (PNG): shared with the pipeline.
walker_module(content PUBLIC glm::glm PRIVATE walker_core PkgConfig::STB PkgConfig::DEFLATE
              ZLIB::ZLIB meshoptimizer::meshoptimizer)
target_compile_definitions(walker_content PUBLIC GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL)
# Posing on the CPU: samplers, pose jobs, blending, AnimatedModel (a component), crowds.
walker_module(animation PUBLIC walker_core walker_content PRIVATE Threads::Threads)
# The sampler's eight-lane blends: one file built for AVX2, used when the CPU has it.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(animation/track_lanes_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
  target_compile_definitions(walker_animation PRIVATE WALKER_HAVE_AVX2_LANES)
endif()
walker_module(input PUBLIC glm::glm walker_core PRIVATE glfw)
walker_module(graphics SOURCES ${CMAKE_BINARY_DIR}/generated/embedded_shaders.cpp
              PUBLIC walker_content
              PRIVATE glfw OpenGL::EGL PkgConfig::STB meshoptimizer::meshoptimizer ${CMAKE_DL_LIBS})
# The Game: the loop that owns the graphics device.
walker_module(app PUBLIC walker_core walker_graphics)

# Every module, for targets that use the whole runtime (tests, benchmarks).
add_library(engine INTERFACE)
target_link_libraries(engine INTERFACE walker_core walker_content walker_animation walker_input
                                       walker_graphics walker_app)

# cmake --install: the module libraries and their headers, as walker::NAME through
# find_package(walker) (cmake/walkerConfig.cmake).
install(TARGETS walker_core walker_content walker_animation walker_input walker_graphics walker_app
                engine
        EXPORT walkerTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(module ${WALKER_MODULE_ORDER})
  install(DIRECTORY ${module}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/engine/${module}
          FILES_MATCHING PATTERN "*.h")
endforeach()
