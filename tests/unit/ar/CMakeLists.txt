arsurf_test(ar_tests SOURCES placement_test.cpp LIBS arsurf::ar arsurf::scene)
