arsurf_test(nav_tests SOURCES szudzik_test.cpp hough_test.cpp navmap_test.cpp navigation_test.cpp
  LIBS arsurf::nav arsurf::scene arsurf::segment)
