# Unit tests of arsurf_scene. (arsurf_scene_dump, which writes a scene as PPM images to look at, is in tools/.)
arsurf_test(scene_tests SOURCES scene_tests.cpp spec_tests.cpp models_test.cpp LIBS arsurf::scene arsurf::io)
target_compile_definitions(scene_tests PRIVATE ARSURF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
