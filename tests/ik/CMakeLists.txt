throwkit_add_test(test_ik SOURCES test_tracker.cpp test_capacity.cpp test_leg_ik.cpp LIBS throwkit::ik)

# No allocation on the hot paths (a replaced global operator new counts them), so a binary of its own.
throwkit_add_test(test_hot_paths SOURCES test_hot_paths.cpp LIBS throwkit::ik throwkit::collision throwkit::srm)
