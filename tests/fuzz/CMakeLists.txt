# libFuzzer targets (clang only: configure with -DCMAKE_CXX_COMPILER=clang++ -DARSURF_FUZZ=ON; scripts/fuzz does it).
# Each links only the modules it exercises, instrumented with ASan + UBSan as the whole build is (top level).
set(_fuzz_targets pcd_fuzz ply_fuzz rgbd_fuzz gltf_fuzz detect_fuzz)
foreach(t ${_fuzz_targets})
  add_executable(${t} ${t}.cpp)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(pcd_fuzz PRIVATE arsurf::io)
target_link_libraries(ply_fuzz PRIVATE arsurf::io)
target_link_libraries(rgbd_fuzz PRIVATE arsurf::io)
target_link_libraries(gltf_fuzz PRIVATE arsurf::io)
target_link_libraries(detect_fuzz PRIVATE arsurf::segment)
add_custom_target(fuzz_targets DEPENDS ${_fuzz_targets})
