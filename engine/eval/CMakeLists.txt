# arsurf_eval: segmentation metrics against ground truth (Hoover 1996, IoU matching, covering). Core only.
arsurf_module(eval
  SOURCES src/metrics.cpp src/report_json.cpp
  PUBLIC arsurf::core
  PRIVATE nlohmann_json::nlohmann_json)
