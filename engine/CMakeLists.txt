add_library(dcv_engine
  src/radial_bound.cpp
  # map geometry (area, angles, δ-contraction, passages)
  src/map_geometry.cpp
  src/map_side.cpp
  src/map_corners.cpp
  src/medial_axis.cpp
  src/contraction_passages.cpp
  src/contraction.cpp
  # visibility
  src/visibility_segments.cpp
  src/visibility.cpp
  src/visibility_clip.cpp
  src/contracted_visibility.cpp
  src/contracted_visibility_envelope.cpp
  # geodesic distance and Voronoi
  src/segment_visibility.cpp
  src/geodesic_map.cpp
  src/geodesic_segment_field.cpp
  src/voronoi_convex.cpp
  src/voronoi_geodesic.cpp
  src/voronoi_cells.cpp
  # densities and quadrature
  src/star_domain_ops.cpp
  src/star_domain_ops_clip.cpp
  src/density.cpp
  src/quadrature.cpp
  src/quadrature_closed_form.cpp
  src/quadrature_line.cpp
  # explored set and frontier
  src/explored_set.cpp
  src/explored_set_free_space.cpp
  src/explored_set_sensed.cpp
  src/explored_set_lattice.cpp
  src/frontier_split.cpp
  # strategies
  src/world_snapshot.cpp
  src/strategy.cpp
  src/strategies/domains.cpp
  src/strategies/centroidal.cpp
  src/strategies/corner_heading.cpp
  src/strategies/min_dist.cpp
  src/strategies/coverage.cpp
  src/strategies/orientation.cpp
  src/strategies/control_law.cpp
)
add_library(dcv::engine ALIAS dcv_engine)
target_include_directories(dcv_engine
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET GLOBAL polyclipping)
target_link_libraries(dcv_engine
  PUBLIC dcv::maps
  PRIVATE CGAL::CGAL Boost::headers Eigen3::Eigen PkgConfig::POLYCLIPPING)
dcv_target_warnings(dcv_engine)
