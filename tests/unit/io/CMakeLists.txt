# Unit tests of arsurf_io: small PCD / PLY / image files written into scratch folders, then read back (the image
# grid tests write the built-in room, arsurf::scene).
arsurf_test(io_tests
  SOURCES pcd_reader_test.cpp ply_reader_test.cpp rgbd_reader_test.cpp writer_test.cpp gltf_reader_test.cpp
          gltf_writer_test.cpp sequence_test.cpp image_grid_test.cpp
  LIBS arsurf::io arsurf::scene PkgConfig::PNG PkgConfig::TIFF nlohmann_json::nlohmann_json)
# The PCD and PLY tests read each legitimate file with PCL's own reader too, and compare.
arsurf_use_pcl(io_tests)
