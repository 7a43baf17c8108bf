throwkit_add_test(test_planners SOURCES test_ballistics.cpp test_profile.cpp LIBS throwkit::planners)
