# arsurf_eval: segmentation metrics against ground truth (Hoover 1996, IoU matching, covering) and their report in
# the JSON style of every output (arsurf::io's json_style.h); the typing score (each surface's shape against the
# truth's).
arsurf_module(eval
  SOURCES src/metrics.cpp src/report_json.cpp src/typing.cpp
  PUBLIC arsurf::core arsurf::io)
