arsurf_test(nav_data_tests
  SOURCES office_test.cpp scan_test.cpp
  LIBS arsurf::nav arsurf::segment arsurf::io
  LABELS data)
