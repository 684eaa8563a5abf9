# The viewer's GL-free parts: the detection worker, the undo history and live streams. (The `arsurf` executable's
# end-to-end tests are in tests/cli.)
arsurf_test(viewer_unit_tests SOURCES worker_test.cpp history_test.cpp live_test.cpp model_loader_test.cpp
            LIBS arsurf_viewer)
