# Walking module tests (GoogleTest): closed forms, known answers and invariants -- no stored outputs.
throwkit_add_test(test_walking
  SOURCES test_lipm.cpp test_foot_placement.cpp test_circle.cpp test_fourier.cpp test_walk.cpp
  LIBS throwkit::walking
  LABELS walking)
