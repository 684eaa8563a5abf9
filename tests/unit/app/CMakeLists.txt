# End-to-end tests of the `arsurf` command line: the built executable run on built-in scenes and hand-made files.
arsurf_test(cli_tests SOURCES cli_test.cpp LIBS arsurf::io arsurf::segment arsurf::scene arsurf::eval
                                             nlohmann_json::nlohmann_json)
# The tests run the executable itself (ARSURF_CLI_PATH), so building them must build it too.
add_dependencies(cli_tests arsurf)

# Hostile inputs: the corpus of bad files (tests/corpus/), values past their sense, outputs that are not files,
# recordings and models that name files outside their folder — run through the executable, bounded in time and
# memory.
arsurf_test(hostile_tests SOURCES hostile_test.cpp LIBS arsurf::io nlohmann_json::nlohmann_json)
add_dependencies(hostile_tests arsurf)
target_compile_definitions(hostile_tests PRIVATE ARSURF_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/corpus")

# The viewer's GL-free parts: the detection worker, the undo history and live streams.
arsurf_test(viewer_unit_tests SOURCES worker_test.cpp history_test.cpp live_test.cpp model_loader_test.cpp
            LIBS arsurf_viewer)
