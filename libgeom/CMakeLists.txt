# sartor::geom — geometry library: meshes and their files, subdivision, hulls, the body frame.
# No Qt, no VTK, no OpenCV. CGAL stays inside its own .cpp files.
add_library(sartor_geom
  src/armpit_hole.cpp
  src/atomic_file.cpp
  src/back_midline.cpp
  src/body_heading.cpp
  src/body_measurement.cpp
  src/body_sweep.cpp
  src/bust_apex.cpp
  src/chest_peak.cpp
  src/convex_envelope.cpp
  src/convex_hull_2d.cpp
  src/flat_least.cpp
  src/girth.cpp
  src/geodesic.cpp
  src/gltf_io.cpp
  src/input_frame.cpp
  src/kneecap.cpp
  src/loft.cpp
  src/lower_body.cpp
  src/mannequin.cpp
  src/mannequin_defaults.cpp
  src/mannequin_fit.cpp
  src/mannequin_sections.cpp
  src/mesh.cpp
  src/measurement_set.cpp
  src/mesh_components.cpp
  src/mesh_io.cpp
  src/mesh_repair.cpp
  src/mesh_patches.cpp
  src/mesh_union.cpp
  src/mesh_validation.cpp
  src/nurbs/approximation.cpp
  src/nurbs/arc_length.cpp
  src/nurbs/averaged_parameters.cpp
  src/nurbs/banded_lu.cpp
  src/nurbs/basis.cpp
  src/nurbs/collocation.cpp
  src/nurbs/conics.cpp
  src/nurbs/curve.cpp
  src/nurbs/curve_evaluator.cpp
  src/nurbs/degree_elevation.cpp
  src/nurbs/grid_lines.cpp
  src/nurbs/interpolation.cpp
  src/nurbs/knot_insertion.cpp
  src/nurbs/parameterization.cpp
  src/nurbs/periodic_curve.cpp
  src/nurbs/reverse_curve.cpp
  src/nurbs/skinning.cpp
  src/nurbs/span_power_form.cpp
  src/nurbs/split_curve.cpp
  src/nurbs/surface.cpp
  src/nurbs/surface_approximation.cpp
  src/nurbs/surface_boundary.cpp
  src/nurbs/surface_curves.cpp
  src/nurbs/surface_interpolation.cpp
  src/nurbs/surface_of_revolution.cpp
  src/nurbs/surface_tessellation.cpp
  src/obj_io.cpp
  src/overlap_cells.cpp
  src/off_io.cpp
  src/placeholder_body.cpp
  src/plane.cpp
  src/point_set_processing.cpp
  src/poisson_surface.cpp
  src/ply_bytes.cpp
  src/ply_io.cpp
  src/polygon_mesh.cpp
  src/polygon_soup.cpp
  src/progress.cpp
  src/seamly_measurements.cpp
  src/seamly_names.cpp
  src/seamly_xml.cpp
  src/section.cpp
  src/split_and_integrate_girth.cpp
  src/stl_io.cpp
  src/straight_length.cpp
  src/subdivision.cpp
  src/surface_curve_length.cpp
  src/surface_distance.cpp
  src/shoulder_neck.cpp
  src/smoothed_extreme.cpp
  src/upper_body.cpp)
add_library(sartor::geom ALIAS sartor_geom)
target_include_directories(sartor_geom PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sartor_geom
  PUBLIC Eigen3::Eigen
  PRIVATE sartor::warnings CGAL::CGAL CGAL::Eigen3_support TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader_double OpenSubdiv::osdCPU
          tinyxml2::tinyxml2)
# The mannequin's proportions are read at run time from the source tree's resources/ by
# default (defaultResourcesDir()); callers that install elsewhere pass their own directory.
target_link_libraries(sartor_geom PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(sartor_geom PRIVATE SARTOR_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
include(pattern.cmake)
