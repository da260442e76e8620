// Must not compile: quat<q1_15> / quat<q1_31> (no 1.0 in the format). tests/freestanding/CMakeLists.txt checks that
// the compiler stops with the library's static_assert message.
qorient::quat<qorient::QO_FMT> q{};
