add_library(dcv_maps
  src/ring.cpp
  src/ring_checks.cpp
  src/point_location.cpp
  src/free_space.cpp
  src/map_normalise.cpp
  src/map_json.cpp
  src/json_input.cpp
  src/grid_read.cpp
  src/grid_trace.cpp
  src/grid_opening.cpp
  src/generated_maps.cpp
)
add_library(dcv::maps ALIAS dcv_maps)
target_include_directories(dcv_maps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dcv_maps
  PUBLIC nlohmann_json::nlohmann_json  # json_input.h returns nlohmann::json
  PRIVATE CGAL::CGAL)
dcv_target_warnings(dcv_maps)
