throwkit_add_test(test_ik SOURCES test_tracker.cpp test_capacity.cpp test_leg_ik.cpp LIBS throwkit::ik)
