# dcv_target_warnings(target): the project's warning set, as errors when
# DCV_WARNINGS_AS_ERRORS is on (CI turns it on).
function(dcv_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12 reports -Wrestrict falsely on std::string concatenation at -O2
    # (GCC bug 105329, fixed in GCC 13); the warning carries no information here.
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(DCV_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
