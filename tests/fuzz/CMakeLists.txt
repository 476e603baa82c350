# libFuzzer targets for the two readers of untrusted bytes: the compiled-content reader and the
# glTF import + processing path. Built only with clang and -DWALKER_FUZZ=ON (see .ci/run); the
# whole tree is then compiled with coverage and ASan + UBSan instrumentation (top-level list).
foreach(target fuzz_model_reader fuzz_gltf_import)
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
target_link_libraries(fuzz_model_reader PRIVATE engine)
target_link_libraries(fuzz_gltf_import PRIVATE pipeline)
