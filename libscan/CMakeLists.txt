# sartor::scan — depth capture and calibration. No Qt, no VTK.
add_library(sartor_scan
  src/camera_intrinsics.cpp
  src/depth_frame.cpp
  src/depth_rasteriser.cpp
  src/openni_runtime.cpp
  src/openni_source.cpp
  src/structured_light_model.cpp
  src/synthetic_capture.cpp
  src/synthetic_sensor.cpp
  src/synthetic_scene.cpp
  src/synthetic_source.cpp
  src/turntable.cpp)
add_library(sartor::scan ALIAS sartor_scan)
target_include_directories(sartor_scan PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sartor_scan
  PUBLIC sartor::geom Eigen3::Eigen
  PRIVATE sartor::warnings sartor::openni2 opencv_core opencv_calib3d)

add_subdirectory(openni_driver)
