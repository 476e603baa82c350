cmake_minimum_required(VERSION 3.25)
project(walker LANGUAGES C CXX)

# A compact OpenGL 3.3 engine mirroring XNA's skeletal-animation chapter, and its demo game.
# Layout: engine/ (runtime libraries, one per module, never linking tinygltf), tools/ (offline
# content pipeline, inspection), game/ (the walker demo), shaders/ (GLSL, embedded), tests/.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(WALKER_CONTENT_DIR ${CMAKE_BINARY_DIR}/content)

option(WALKER_BUILD_TESTS "Build the tests" ON)
option(WALKER_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(WALKER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WALKER_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)

if(WALKER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "WALKER_FUZZ needs clang (configure with CC=clang-14 CXX=clang++-14)")
  endif()
  # Everything the fuzz targets link gets coverage feedback and the sanitizers.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(WALKER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(Threads REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(assimp REQUIRED)
find_package(meshoptimizer REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# A multiply and an add stay two roundings, whatever -march a build adds: the sampler's SIMD paths
# give the scalar path's bits only while the compiler fuses neither (docs/animation.md, Samplers).
add_compile_options(-ffp-contract=off)

include(GNUInstallDirs)
include(cmake/EmbedShaders.cmake)

add_subdirectory(engine)
add_subdirectory(tools)
add_subdirectory(content)
add_subdirectory(game)

include(cmake/ModuleLayers.cmake)
walker_write_module_layers(OUTPUT ${CMAKE_BINARY_DIR}/module_layers.json FOLDERS
  engine/core walker_core engine/content walker_content engine/animation walker_animation
  engine/input walker_input engine/graphics walker_graphics engine/app walker_app
  tools/pipeline pipeline tools/inspect inspect tools/contentc contentc tools/herogen herogen
  game walker_game game/main.cpp walker)
# find_package(walker) for projects built against an installed tree: the module libraries'
# targets, after the packages their links name.
install(EXPORT walkerTargets NAMESPACE walker:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/walker)
install(FILES cmake/walkerConfig.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/walker)

if(WALKER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WALKER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
