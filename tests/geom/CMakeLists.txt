sartor_add_gtest(test_geom unit
  test_body_heading.cpp
  test_body_measurement.cpp
  test_convex_envelope.cpp
  test_convex_hull_2d.cpp
  test_girth.cpp
  test_input_frame.cpp
  test_loft.cpp
  test_mannequin.cpp
  test_mannequin_fit.cpp
  test_mannequin_scan_defects.cpp
  test_measured_body.cpp
  test_mesh_formats.cpp
  test_mesh_components.cpp
  test_mesh_repair.cpp
  test_mesh_io.cpp
  test_mesh_union.cpp
  test_mesh_validation.cpp
  test_placeholder_body.cpp
  test_ply_bytes.cpp
  test_point_set.cpp
  test_progress.cpp
  test_seamly_measurements.cpp
  test_section.cpp
  test_subdivision.cpp
  test_surface_distance.cpp
  test_surface_lengths.cpp
  test_upper_body_measurement.cpp
  test_flat_least.cpp)
target_link_libraries(test_geom PRIVATE sartor::geom)
# The upper-body tests check libgeom's private tape and oblique-girth helpers on closed forms.
target_include_directories(test_geom PRIVATE ${PROJECT_SOURCE_DIR}/libgeom/src)
add_subdirectory(nurbs)
add_subdirectory(pattern)
