# DCV_SANITIZE=ON builds every project target (libraries, the CLI, tests, benchmarks) with
# AddressSanitizer and UndefinedBehaviorSanitizer. Any UB report is fatal
# (-fno-sanitize-recover=undefined), so a sanitized run either passes clean or stops at the
# first finding. Used by `scripts/test.sh --sanitize` / `scripts/sanitize.sh` in their own
# build folder (build-sanitize/); see docs/testing.md.
#
# UBSan's vptr check is off by default (DCV_SANITIZE_VPTR): CGAL's arrangements downcast their
# DCEL records on every iterator step (CGAL/cgal#9140), and every such failed check takes the
# slow, syscall-based path of the UBSan runtime, suppressed or not: the map-import test
# maps.GridImport.PseudoRandomGridsGiveTheExactCellAreaAndAFixedPoint takes 127 s of CPU with
# it, 3 s without. DCV_SANITIZE_VPTR=ON turns it back on for an occasional audit, with the
# CGAL entries of cmake/sanitizers/ubsan.supp.
#
# Include this before the add_subdirectory() calls: add_compile_options/add_link_options
# apply to the targets defined after them, in this directory and below.
option(DCV_SANITIZE_VPTR "With DCV_SANITIZE: keep UBSan's vptr check (slow with CGAL)" OFF)
if(DCV_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "DCV_SANITIZE needs GCC or Clang (-fsanitize=address,undefined)")
  endif()
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    message(WARNING "DCV_SANITIZE with a Release build: stack traces lack line numbers; "
                    "scripts/sanitize.sh uses RelWithDebInfo at -O1 -g1")
  endif()
  set(DCV_SANITIZE_FLAGS
    -fsanitize=address,undefined
    -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  if(NOT DCV_SANITIZE_VPTR)
    list(APPEND DCV_SANITIZE_FLAGS -fno-sanitize=vptr)
  endif()
  add_compile_options(${DCV_SANITIZE_FLAGS})
  add_link_options(-fsanitize=address,undefined)
  message(STATUS "DCV_SANITIZE: ${DCV_SANITIZE_FLAGS}")
endif()
