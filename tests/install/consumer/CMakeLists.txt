# A project outside walker's tree: it finds an installed walker and links only the animation
# module, which brings content and core, and no GL.
cmake_minimum_required(VERSION 3.25)
project(walker_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(walker REQUIRED)
add_executable(pose_model pose_model.cpp)
target_link_libraries(pose_model PRIVATE walker::animation)
