# sartor-cli — CLI11 front end over sartor::core.
add_executable(sartor_cli
  main.cpp
  calibrate_command.cpp
  calibrate_stereo_command.cpp
  calibrate_turntable_command.cpp
  calibration_board_option.cpp
  calibration_images.cpp
  curve_command.cpp
  demo_command.cpp
  input_frame_options.cpp
  mannequin_command.cpp
  measure_command.cpp
  mesh_command.cpp
  output.cpp
  pattern_command.cpp
  project_command.cpp
  scan_cloud_command.cpp
  scan_reconstruct_command.cpp
  scan_record_command.cpp
  section_command.cpp
  points_csv.cpp
  scan_command.cpp
  version_command.cpp)
set_target_properties(sartor_cli PROPERTIES OUTPUT_NAME sartor-cli)
target_link_libraries(sartor_cli PRIVATE sartor::warnings sartor::core CLI11::CLI11 nlohmann_json::nlohmann_json)
# OpenNI2 loads the build tree's private runtime and its drivers (cmake/SartorOpenNI2.cmake):
# `scan devices --synthetic` lists the synthetic sensor's driver, built first.
add_dependencies(sartor_cli sartor_openni_synth)
