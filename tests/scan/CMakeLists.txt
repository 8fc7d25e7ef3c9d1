sartor_add_gtest(test_scan unit
  test_camera_intrinsics.cpp
  test_depth_frame.cpp
  test_openni_runtime.cpp
  test_synthetic_capture.cpp
  test_synthetic_sensor.cpp)
target_link_libraries(test_scan PRIVATE sartor::scan)
