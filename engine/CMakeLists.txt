add_library(dcv_engine
  # Sub-modules, one folder each in src/, include/dcv/engine/ and tests/engine/
  # (docs/architecture.md has the module map).
  # geometry: map geometry (area, angles), wall corners, medial axis,
  # δ-contraction and passages
  src/geometry/map_geometry.cpp
  src/geometry/map_corners.cpp
  src/geometry/medial_axis.cpp
  src/geometry/contraction_passages.cpp
  src/geometry/contraction.cpp
  # visibility: bucketed map segments, visibility polygons V(p) and V*_r(p), clipping,
  # contracted visibility in Q_ε
  src/visibility/map_segments.cpp
  src/visibility/visibility.cpp
  src/visibility/visibility_clip.cpp
  src/visibility/visibility_expansion.cpp
  src/visibility/contracted_visibility.cpp
  src/visibility/contracted_visibility_envelope.cpp
  # geodesic: point-to-point visibility, geodesic distance, distance to frontier
  # segments, Voronoi partitions
  src/geodesic/point_visibility.cpp
  src/geodesic/geodesic_map.cpp
  src/geodesic/geodesic_segment_field.cpp
  src/geodesic/arc_runs.cpp
  src/geodesic/voronoi_convex.cpp
  src/geodesic/voronoi_geodesic.cpp
  src/geodesic/voronoi_cells.cpp
  # domains: star-shaped domains, densities, quadrature
  src/domains/star_domain.cpp
  src/domains/star_domain_ops.cpp
  src/domains/star_domain_ops_clip.cpp
  src/domains/density.cpp
  src/domains/quadrature.cpp
  src/domains/quadrature_closed_form.cpp
  src/domains/quadrature_line.cpp
  # explored: explored set S, free space, sensed polygons, frontier split
  src/explored/explored_set.cpp
  src/explored/explored_set_free_space.cpp
  src/explored/explored_set_sensed.cpp
  src/explored/explored_set_lattice.cpp
  src/explored/frontier_split.cpp
  # strategies: the frozen world, the interface, the factory, the laws
  src/strategies/world_snapshot.cpp
  src/strategies/strategy.cpp
  src/strategies/strategy_factory.cpp
  src/strategies/integration_domains.cpp
  src/strategies/centroidal.cpp
  src/strategies/corner_heading.cpp
  src/strategies/min_dist.cpp
  src/strategies/frontier_cells.cpp
  src/strategies/grid_paths.cpp
  src/strategies/coverage.cpp
  src/strategies/orientation.cpp
  src/strategies/control_law.cpp
  src/strategies/critical_point.cpp
)
add_library(dcv::engine ALIAS dcv_engine)
target_include_directories(dcv_engine
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET GLOBAL polyclipping)
target_link_libraries(dcv_engine
  PUBLIC dcv::maps
  PRIVATE CGAL::CGAL Boost::headers PkgConfig::POLYCLIPPING)
dcv_target_warnings(dcv_engine)
