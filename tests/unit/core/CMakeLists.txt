arsurf_test(core_tests
  SOURCES parse_test.cpp memory_test.cpp surface_test.cpp moments_test.cpp
  LIBS arsurf::core)
