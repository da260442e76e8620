# Host programs: the examples (and qorient-hid, the HID demo).
add_executable(qorient_example_rotation examples/rotation.cpp)
target_link_libraries(qorient_example_rotation PRIVATE qorient::qorient)
target_compile_options(qorient_example_rotation PRIVATE ${QORIENT_WARNINGS})
