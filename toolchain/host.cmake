# Native host build with the system GCC: compilers only (the presets add sanitizer flags).
set(CMAKE_C_COMPILER gcc)
set(CMAKE_CXX_COMPILER g++)
