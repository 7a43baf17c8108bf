throwkit_add_test(test_ik SOURCES test_tracker.cpp LIBS throwkit::ik)
