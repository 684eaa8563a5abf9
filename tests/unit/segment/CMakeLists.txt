arsurf_test(segment_tests
  SOURCES growing_test.cpp pipeline_test.cpp description_test.cpp edits_test.cpp fast_supervoxels_test.cpp
          octree_supervoxels_test.cpp refinement_test.cpp noise_test.cpp tracking_test.cpp param_table_test.cpp
  LIBS arsurf::segment arsurf::scene arsurf::eval arsurf::io nlohmann_json::nlohmann_json)
arsurf_test(detect_builtin_tests
  SOURCES detect_builtin_test.cpp tracking_walk_test.cpp primitives_test.cpp
  LIBS arsurf::segment arsurf::scene arsurf::eval arsurf::ar)
