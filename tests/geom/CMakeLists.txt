sartor_add_gtest(test_geom unit
  test_body_measurement.cpp
  test_convex_envelope.cpp
  test_convex_hull_2d.cpp
  test_girth.cpp
  test_input_frame.cpp
  test_loft.cpp
  test_mannequin.cpp
  test_mannequin_fit.cpp
  test_mesh_formats.cpp
  test_mesh_io.cpp
  test_mesh_validation.cpp
  test_placeholder_body.cpp
  test_progress.cpp
  test_seamly_measurements.cpp
  test_section.cpp
  test_subdivision.cpp
  test_surface_lengths.cpp)
target_link_libraries(test_geom PRIVATE sartor::geom)
add_subdirectory(nurbs)
