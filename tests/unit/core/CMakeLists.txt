arsurf_test(core_tests
  SOURCES parse_test.cpp
  LIBS arsurf::core)
