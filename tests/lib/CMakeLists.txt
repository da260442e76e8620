# One test executable per library header (tests/lib/<header>_test.cpp). Add one line per suite.
qorient_add_gtest(fixed_test SOURCES fixed_test.cpp)
qorient_add_gtest(math_fixed_test SOURCES math_fixed_test.cpp LABELS unit accuracy)
