# libFuzzer targets for the readers of untrusted bytes: the compiled-content reader, the glTF
# import + processing path and the Assimp import + conversion path (.x, .dae, .fbx). Built only
# with clang and -DWALKER_FUZZ=ON (see .ci/run); the whole tree is then compiled with coverage and
# ASan + UBSan instrumentation (top-level list).
foreach(target fuzz_model_reader fuzz_gltf_import fuzz_assimp_import)
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
target_link_libraries(fuzz_model_reader PRIVATE engine)
target_link_libraries(fuzz_gltf_import PRIVATE pipeline)
target_link_libraries(fuzz_assimp_import PRIVATE pipeline)
