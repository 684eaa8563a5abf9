arsurf_test(ar_tests SOURCES placement_test.cpp spots_test.cpp augment_test.cpp LIBS arsurf::ar arsurf::scene)
