# arsurf_eval: segmentation metrics against ground truth (Hoover 1996, IoU matching, covering), and their report
# in the JSON style of every output (arsurf::io's json_style.h).
arsurf_module(eval
  SOURCES src/metrics.cpp src/report_json.cpp
  PUBLIC arsurf::core arsurf::io)
