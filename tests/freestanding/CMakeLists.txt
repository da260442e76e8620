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
