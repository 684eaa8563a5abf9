arsurf_test(segment_data_tests
  SOURCES mosd_test.cpp fast_vs_vccs_test.cpp live_redwood_test.cpp models_test.cpp
  LIBS arsurf::segment arsurf::io arsurf::eval arsurf::scene
  LABELS data)
