sartor_add_gtest(test_cli cli
  test_cli.cpp
  test_cli_calibrate.cpp
  test_cli_calibrate_extrinsics.cpp
  test_cli_curve.cpp
  test_cli_mannequin.cpp
  test_cli_pattern.cpp
  test_cli_project.cpp
  test_cli_scan.cpp
  test_cli_scan_record.cpp
  test_cli_scan_reconstruct.cpp)
add_dependencies(test_cli sartor_cli)
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json sartor::geom sartor::scan)
target_compile_definitions(test_cli PRIVATE SARTOR_CLI="$<TARGET_FILE:sartor_cli>")
