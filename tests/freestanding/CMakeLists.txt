# Every public header compiles on its own, hosted and freestanding (-ffreestanding -fno-exceptions -fno-rtti),
# warning-free with the project's warnings as errors. One CTest test per header and mode.
file(GLOB qorient_public_headers CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/lib/include/qorient/*.hpp")
set(fs_flags -std=c++17 -fsyntax-only -Werror ${QORIENT_WARNINGS} -I${PROJECT_SOURCE_DIR}/lib/include)
foreach(h IN LISTS qorient_public_headers)
  get_filename_component(hn ${h} NAME_WE)
  add_test(NAME header_${hn}_hosted
    COMMAND ${CMAKE_CXX_COMPILER} ${fs_flags} -x c++ -include ${h} /dev/null)
  add_test(NAME header_${hn}_freestanding
    COMMAND ${CMAKE_CXX_COMPILER} ${fs_flags} -ffreestanding -fno-exceptions -fno-rtti -x c++ -include ${h} /dev/null)
  set_tests_properties(header_${hn}_hosted header_${hn}_freestanding PROPERTIES LABELS "freestanding")
endforeach()

# The same with Clang when it is installed (the Quick start installs it for the fuzz preset): the headers are not
# GCC-only.
find_program(QORIENT_CLANGXX NAMES clang++ clang++-14)
if(QORIENT_CLANGXX AND NOT CMAKE_CROSSCOMPILING AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  foreach(h IN LISTS qorient_public_headers)
    get_filename_component(hn ${h} NAME_WE)
    add_test(NAME header_${hn}_clang
      COMMAND ${QORIENT_CLANGXX} ${fs_flags} -ffreestanding -fno-exceptions -fno-rtti -x c++ -include ${h} /dev/null)
    set_tests_properties(header_${hn}_clang PROPERTIES LABELS "freestanding")
  endforeach()
endif()

# Quaternion code rejects formats without 1.0 with a clear message (a compile that must fail, with that message).
foreach(fmt q1_15 q1_31)
  add_test(NAME quat_rejects_${fmt}
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -I${PROJECT_SOURCE_DIR}/lib/include -x c++ -include qorient/quat.hpp
      -DQO_FMT=${fmt} ${CMAKE_CURRENT_SOURCE_DIR}/quat_rejects.cpp)
  set_tests_properties(quat_rejects_${fmt} PROPERTIES LABELS "freestanding" PASS_REGULAR_EXPRESSION "cannot hold it")
endforeach()
