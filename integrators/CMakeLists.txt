add_library(dcv_integrators
  src/cvode_integrator.cpp
  src/runge_kutta_integrator.cpp
  src/run_config.cpp
  src/trace.cpp
  src/control_settings.cpp
  src/ode_state.cpp
  src/closed_loop_model.cpp
  src/robot_dynamics.cpp
  src/start_positions.cpp
  src/cell_measure.cpp
  src/admissible_move.cpp
  src/exploration_loop.cpp
  src/discrete_run.cpp
  src/continuous_run.cpp
)
add_library(dcv::integrators ALIAS dcv_integrators)
target_include_directories(dcv_integrators PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcv_integrators PUBLIC dcv::engine PRIVATE SUNDIALS::cvode_shared)
dcv_target_warnings(dcv_integrators)
