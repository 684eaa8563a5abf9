# End-to-end tests of the `arsurf` command line, one file per command: the built executable (ARSURF_CLI_PATH) run on
# built-in scenes and hand-made files, without a display. Every test here is labelled `cli`; the ones whose runs draw
# with OpenGL (off screen, OSMesa: render, screenshots, clicks) are in the *_gl_test.cpp files, built into their own
# executables and labelled `render` too, so that `ctest -LE 'render|window|data'` needs no GL. None reads the shared
# data folder (a test that did would go in an executable labelled `data`).
set_property(DIRECTORY PROPERTY LABELS cli)
set(_cli_libs arsurf::io arsurf::segment arsurf::scene arsurf::eval nlohmann_json::nlohmann_json)

# The commands: viewer (no command), detect, inputs (reading and refusing files), eval, render, place, path, live,
# the JSON they all write (checked against docs/arsurf.schema.json by Debian's python3-jsonschema), and the README's
# examples, run and compared with what the README shows.
arsurf_test(cli_tests
  SOURCES viewer_test.cpp detect_test.cpp inputs_test.cpp eval_test.cpp render_test.cpp place_test.cpp path_test.cpp
          live_test.cpp json_test.cpp batch_test.cpp readme_test.cpp
  LIBS ${_cli_libs})
# Debian's python3 (with python3-jsonschema) first, not a python3 of someone's own earlier in PATH.
find_program(ARSURF_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(ARSURF_PYTHON3 python3)
if(NOT ARSURF_PYTHON3)
  set(ARSURF_PYTHON3 "")
endif()
target_compile_definitions(cli_tests PRIVATE ARSURF_PYTHON3="${ARSURF_PYTHON3}"
                                             ARSURF_VALIDATE_JSON="${CMAKE_CURRENT_SOURCE_DIR}/validate_json.py"
                                             ARSURF_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
                                             ARSURF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
arsurf_test(cli_render_tests
  SOURCES viewer_gl_test.cpp render_gl_test.cpp place_gl_test.cpp
  LIBS ${_cli_libs}
  LABELS render)

# Hostile inputs: the corpus of bad files (tests/corpus/), values past their sense, outputs that are not files,
# recordings and models that name files outside their folder — run through the executable, bounded in time and
# memory.
arsurf_test(hostile_tests SOURCES hostile_test.cpp LIBS arsurf::io nlohmann_json::nlohmann_json)
target_compile_definitions(hostile_tests PRIVATE ARSURF_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/corpus")
arsurf_test(hostile_render_tests SOURCES hostile_gl_test.cpp LIBS arsurf::io LABELS render)

# The tests run the executable itself, so building them must build it too.
foreach(t cli_tests cli_render_tests hostile_tests hostile_render_tests)
  add_dependencies(${t} arsurf)
endforeach()
