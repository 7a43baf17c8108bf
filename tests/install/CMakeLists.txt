add_test(NAME install_and_find_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} "${THROWKIT_SANITIZE}")
set_tests_properties(install_and_find_package PROPERTIES LABELS install TIMEOUT 300 RUN_SERIAL TRUE)
