arsurf_test(render_unit_tests
  SOURCES camera_test.cpp palette_view_test.cpp layers_test.cpp
  LIBS arsurf::render arsurf::scene)
