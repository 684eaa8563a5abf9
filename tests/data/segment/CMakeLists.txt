arsurf_test(segment_data_tests
  SOURCES mosd_test.cpp
  LIBS arsurf::segment arsurf::io arsurf::eval
  LABELS data)
