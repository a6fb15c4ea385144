# libFuzzer targets (HANIM_BUILD_FUZZERS=ON, clang). Each one feeds the bytes to one reader and
# checks what must hold on any input; scripts/fuzz builds, seeds and runs them.
foreach(target fuzz_classic fuzz_xml fuzz_x3d_json fuzz_bvh fuzz_roundtrip fuzz_keys fuzz_gltf)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE hanim::core hanim_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
