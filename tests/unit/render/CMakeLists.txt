arsurf_test(render_unit_tests
  SOURCES camera_test.cpp
  LIBS arsurf::render arsurf::scene)
