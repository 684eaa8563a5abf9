# Render tests: OpenGL through OSMesa (off screen) and a GLFW window under Xvfb. `ctest -L golden` runs the goldens.
set_property(DIRECTORY PROPERTY LABELS render)
set(_render_libs arsurf::render arsurf::scene arsurf::segment arsurf::io arsurf::ar arsurf::nav arsurf_golden_support)

arsurf_test(render_golden_tests SOURCES golden_test.cpp LIBS ${_render_libs} LABELS golden)
arsurf_test(render_gl_tests SOURCES renderer_test.cpp LIBS ${_render_libs})

# The whole app (panels included): the off-screen golden, and the real window under Xvfb.
add_executable(render_app_tests app_test.cpp)
target_link_libraries(render_app_tests PRIVATE arsurf_test_support arsurf_golden_support arsurf_viewer arsurf::scene)
arsurf_warnings(render_app_tests)
target_compile_definitions(render_app_tests PRIVATE ARSURF_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/corpus")
add_dependencies(render_app_tests arsurf)
add_test(NAME app.golden COMMAND render_app_tests --gtest_filter=AppGolden.*)
set_tests_properties(app.golden PROPERTIES LABELS "golden;render" TIMEOUT 300 ENVIRONMENT "DISPLAY=")
add_test(NAME app.editing COMMAND render_app_tests --gtest_filter=AppEditing.*)
set_tests_properties(app.editing PROPERTIES LABELS "render" TIMEOUT 300)
add_test(NAME app.navigation COMMAND render_app_tests --gtest_filter=AppNavigation.*)
set_tests_properties(app.navigation PROPERTIES LABELS "render" TIMEOUT 300)
add_test(NAME app.live COMMAND render_app_tests --gtest_filter=AppLive.*)
set_tests_properties(app.live PROPERTIES LABELS "render" TIMEOUT 300)
add_test(NAME app.reliability COMMAND render_app_tests --gtest_filter=AppReliability.*)
set_tests_properties(app.reliability PROPERTIES LABELS "render" TIMEOUT 300)

# Goldens change only through this target; review the new pictures in the diff before committing them.
add_custom_target(update-goldens
  COMMAND ${CMAKE_COMMAND} -E env ARSURF_UPDATE_GOLDENS=1 $<TARGET_FILE:render_golden_tests>
          --gtest_filter=*Match*Golden*
  COMMAND ${CMAKE_COMMAND} -E env ARSURF_UPDATE_GOLDENS=1 $<TARGET_FILE:render_app_tests> --gtest_filter=AppGolden.*
  DEPENDS render_golden_tests render_app_tests
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
  COMMENT "Rewriting screenshots/golden/ from the current renderer"
  VERBATIM)

# The window test needs a display: ctest starts a private Xvfb server for it (xvfb-run -a picks a free number).
add_executable(render_window_tests window_test.cpp)
target_link_libraries(render_window_tests PRIVATE arsurf_test_support ${_render_libs} PkgConfig::GLFW)
arsurf_warnings(render_window_tests)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME render.window_vs_offscreen
           COMMAND ${XVFB_RUN} -a -s "-screen 0 800x600x24" $<TARGET_FILE:render_window_tests>)
else()
  add_test(NAME render.window_vs_offscreen COMMAND render_window_tests)  # skips without a display
endif()
set_tests_properties(render.window_vs_offscreen PROPERTIES LABELS "render;window" TIMEOUT 300)
if(XVFB_RUN)
  add_test(NAME app.window COMMAND ${XVFB_RUN} -a -s "-screen 0 1400x900x24" $<TARGET_FILE:render_app_tests>
                                   --gtest_filter=AppWindow.*)
else()
  add_test(NAME app.window COMMAND render_app_tests --gtest_filter=AppWindow.*)
endif()
set_tests_properties(app.window PROPERTIES LABELS "render;window" TIMEOUT 300)

# Under the sanitizers: the windows' GL driver (Mesa's, loaded by GLX) is unloaded at exit, so LeakSanitizer can
# neither name nor be told to skip what it keeps; the window tests run without leak checking (everything else,
# the off-screen drawing included, keeps it).
if(ARSURF_SANITIZE)
  set_tests_properties(render.window_vs_offscreen app.window PROPERTIES
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
