# Unit tests of arsurf_scene, and arsurf_scene_dump: a tool that writes a scene as PPM images to look at.
arsurf_test(scene_tests SOURCES scene_tests.cpp spec_tests.cpp models_test.cpp LIBS arsurf::scene arsurf::io)
target_compile_definitions(scene_tests PRIVATE ARSURF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(arsurf_scene_dump scene_dump.cpp)
target_link_libraries(arsurf_scene_dump PRIVATE arsurf::scene)
arsurf_warnings(arsurf_scene_dump)
