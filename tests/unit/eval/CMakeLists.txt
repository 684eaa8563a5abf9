# eval_tests: Hoover / IoU / covering metrics on hand-built and seeded random labellings, the report writers, and
# the typing score on hand-built labellings.
arsurf_test(eval_tests
  SOURCES metrics_test.cpp metrics_property_test.cpp report_json_test.cpp typing_test.cpp
  LIBS arsurf::eval nlohmann_json::nlohmann_json)
