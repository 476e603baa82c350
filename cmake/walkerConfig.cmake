# find_package(walker): the engine's module libraries as walker::core, walker::content,
# walker::animation, walker::input, walker::graphics, walker::app and walker::engine (all of them).
# Each links the modules below it (docs/ARCHITECTURE.md); the packages found here are the ones
# their links name, so a project that links only walker::animation needs no GL at run time.
include(CMakeFindDependencyMacro)
find_dependency(glm)
find_dependency(ZLIB)
find_dependency(Threads)
find_dependency(glfw3 3.3)
find_dependency(OpenGL COMPONENTS EGL)
find_dependency(meshoptimizer)
find_dependency(PkgConfig)
if(NOT TARGET PkgConfig::STB)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
endif()
if(NOT TARGET PkgConfig::DEFLATE)
  pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate)
endif()
include(${CMAKE_CURRENT_LIST_DIR}/walkerTargets.cmake)
