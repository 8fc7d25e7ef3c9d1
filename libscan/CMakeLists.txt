# sartor::scan — depth capture and calibration. No Qt, no VTK.
add_library(sartor_scan
  src/board.cpp
  src/board_corner_noise.cpp
  src/board_detection.cpp
  src/board_image.cpp
  src/board_layout.cpp
  src/board_pdf.cpp
  src/board_render.cpp
  src/calibration_file.cpp
  src/calibration_intrinsics.cpp
  src/calibration_opencv.cpp
  src/calibration_rig.cpp
  src/calibration_stereo.cpp
  src/calibration_turntable.cpp
  src/camera_intrinsics.cpp
  src/capture_session.cpp
  src/charuco_opencv.cpp
  src/depth_frame.cpp
  src/depth_image_io.cpp
  src/depth_rasteriser.cpp
  src/depth_smoothing.cpp
  src/floor_plane.cpp
  src/openni_runtime.cpp
  src/openni_source.cpp
  src/organised_cloud.cpp
  src/point_cloud.cpp
  src/multiview_registration.cpp
  src/point_to_plane_icp.cpp
  src/reconstruction.cpp
  src/session_recording.cpp
  src/structured_light_model.cpp
  src/subject_segmentation.cpp
  src/synthetic_capture.cpp
  src/synthetic_sensor.cpp
  src/synthetic_scene.cpp
  src/synthetic_source.cpp
  src/temporal_average.cpp
  src/tsdf_volume.cpp
  src/turntable.cpp)
# The TSDF's voxel loops: vectorised and without errno on the square root, as the depth-to-points loops.
set_source_files_properties(src/tsdf_volume.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
add_library(sartor::scan ALIAS sartor_scan)
target_include_directories(sartor_scan PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sartor_scan
  PUBLIC sartor::geom Eigen3::Eigen
  PRIVATE sartor::warnings nanoflann::nanoflann nlohmann_json::nlohmann_json sartor::openni2 opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d opencv_aruco)

# Depth to points: its row loops are written to vectorise, which -O2's cheap cost model leaves undone;
# -fno-math-errno lets the normals' square roots vectorise (they never take a negative).
set_source_files_properties(src/organised_cloud.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
add_subdirectory(openni_driver)
