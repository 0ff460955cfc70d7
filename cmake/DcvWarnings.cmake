# dcv_target_warnings(target): the project's warning set, as errors when
# DCV_WARNINGS_AS_ERRORS is on (CI turns it on).
function(dcv_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(DCV_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
