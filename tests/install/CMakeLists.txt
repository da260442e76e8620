# find_package(qorient) after cmake --install, and add_subdirectory users, get qorient::qorient.
add_test(NAME install_find_package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_find_package PROPERTIES LABELS "unit" TIMEOUT 300)
