add_library(dcv_analysis
  src/batch_plan.cpp
  src/batch_statistics.cpp
  src/range_bounds.cpp
  src/replay.cpp
  src/team_objective.cpp
  src/lyapunov.cpp
  src/theorem_verification.cpp
  src/time_mode_comparison.cpp
  src/vector_field.cpp
)
add_library(dcv::analysis ALIAS dcv_analysis)
target_include_directories(dcv_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcv_analysis PUBLIC dcv::engine dcv::integrators)
dcv_target_warnings(dcv_analysis)
