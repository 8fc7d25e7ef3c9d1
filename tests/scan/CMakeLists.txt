sartor_add_gtest(test_scan unit
  test_board.cpp
  test_board_render.cpp
  test_calibration.cpp
  test_calibration_extrinsics.cpp
  test_calibration_file.cpp
  test_calibration_opencv_samples.cpp
  test_camera_intrinsics.cpp
  test_capture_session.cpp
  test_depth_frame.cpp
  test_depth_smoothing.cpp
  test_depth_image_io.cpp
  test_floor_plane.cpp
  test_openni_runtime.cpp
  test_openni_source.cpp
  test_organised_cloud.cpp
  test_multiview_registration.cpp
  test_point_to_plane_icp.cpp
  test_reconstruction.cpp
  test_subject_segmentation.cpp
  test_synthetic_capture.cpp
  test_synthetic_scene.cpp
  test_synthetic_sensor.cpp
  test_temporal_average.cpp
  test_tsdf_volume.cpp)
target_link_libraries(test_scan PRIVATE sartor::scan nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs opencv_aruco)
# OpenNI2 in test_scan loads the build tree's private runtime and its drivers (see
# cmake/SartorOpenNI2.cmake): the synthetic sensor's driver must be built first.
add_dependencies(test_scan sartor_openni_synth)
