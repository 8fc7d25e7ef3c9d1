sartor_add_gtest(test_core unit
  test_capture.cpp
  test_demo.cpp
  test_document.cpp
  test_project_file.cpp
  test_pattern_document.cpp
  test_recovery.cpp
  test_tape.cpp
  test_turntable_calibration.cpp)
target_link_libraries(test_core PRIVATE sartor::core nlohmann_json::nlohmann_json)
# The turntable calibration renders its board with the scan tests' helpers.
target_include_directories(test_core PRIVATE ${PROJECT_SOURCE_DIR}/tests/scan)
# The capture tests open the synthetic sensor through OpenNI2 (its driver is built first).
add_dependencies(test_core sartor_openni_synth)

# The archive tests also write hostile archives with libzip directly.
pkg_check_modules(libzip REQUIRED IMPORTED_TARGET libzip>=1.7)
sartor_add_gtest(test_core_archive unit test_zip_archive.cpp)
target_link_libraries(test_core_archive PRIVATE sartor::core PkgConfig::libzip)
