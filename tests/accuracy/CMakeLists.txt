# Accuracy reports (not tests): each qorient_accuracy_* prints one markdown section of docs/accuracy.md.
# Regenerate the page: tests/accuracy/make-accuracy-md build/release > docs/accuracy.md
add_executable(qorient_accuracy_math math_accuracy.cpp)
target_link_libraries(qorient_accuracy_math PRIVATE qorient::qorient)
