throwkit_add_test(test_ik SOURCES test_tracker.cpp test_capacity.cpp LIBS throwkit::ik)
