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
  test_openni_runtime.cpp
  test_synthetic_capture.cpp
  test_synthetic_sensor.cpp)
target_link_libraries(test_scan PRIVATE sartor::scan nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs opencv_aruco)
