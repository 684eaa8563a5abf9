# Data tests of arsurf_io on the shared third-party clouds and RGB-D frames (each skips when the data is absent).
arsurf_test(io_data_tests
  SOURCES io_data_test.cpp gltf_data_test.cpp
  LIBS arsurf::io PkgConfig::PNG
  LABELS data)
