# The viewer's document and its parts, without a window, ImGui or GL: the document itself (opening, detecting,
# editing, placing, exporting), the detection worker, the undo history, live streams and the model loader. (The
# `arsurf` executable's end-to-end tests are in tests/cli; the viewer's panels drawn, in tests/render.)
arsurf_test(viewer_unit_tests
  SOURCES document_test.cpp worker_test.cpp history_test.cpp live_test.cpp model_loader_test.cpp file_chooser_test.cpp
  LIBS arsurf_document)
