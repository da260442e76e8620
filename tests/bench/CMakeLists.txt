# Google Benchmark targets (not tests). Build with the `release` preset:
#   cmake --preset release && cmake --build build/release --target qorient_math_bench && build/release/tests/bench/qorient_math_bench
find_package(benchmark REQUIRED)
find_package(PkgConfig)

add_executable(qorient_math_bench
  math_fixed_bench.cpp
  math_float_bench.cpp)
target_link_libraries(qorient_math_bench PRIVATE qorient::qorient benchmark::benchmark benchmark::benchmark_main)

# libfixmath (Debian libfixmath-dev: a static library and headers) is the peer for q16_16.
find_path(QORIENT_LIBFIXMATH_INCLUDE NAMES libfixmath/fix16.h)
find_library(QORIENT_LIBFIXMATH NAMES libfixmath fixmath)
if(QORIENT_LIBFIXMATH_INCLUDE AND QORIENT_LIBFIXMATH)
  target_include_directories(qorient_math_bench PRIVATE ${QORIENT_LIBFIXMATH_INCLUDE})
  target_link_libraries(qorient_math_bench PRIVATE ${QORIENT_LIBFIXMATH})
  target_compile_definitions(qorient_math_bench PRIVATE QORIENT_HAVE_LIBFIXMATH=1)
endif()
