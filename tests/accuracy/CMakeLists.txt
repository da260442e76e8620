# Accuracy tools: each prints a markdown section of docs/accuracy.md (run them from a Release build).
add_executable(qorient_accuracy_rotation rotation_accuracy.cpp)
target_link_libraries(qorient_accuracy_rotation PRIVATE qorient::qorient)
target_compile_options(qorient_accuracy_rotation PRIVATE ${QORIENT_WARNINGS})
add_executable(qorient_accuracy_arcball arcball_accuracy.cpp)
target_link_libraries(qorient_accuracy_arcball PRIVATE qorient::qorient)
add_executable(qorient_accuracy_interp interp_accuracy.cpp)
target_link_libraries(qorient_accuracy_interp PRIVATE qorient::qorient)
target_compile_options(qorient_accuracy_interp PRIVATE ${QORIENT_WARNINGS})
