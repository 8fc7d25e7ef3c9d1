# sartor::core — the document model and the operations the CLI and GUI share. No Qt, no VTK.
# The project file is a zip (zip_archive.cpp). pkg-config: Debian 12's libzip CMake config
# fails unless the zipcmp, zipmerge and ziptool packages are installed too.
pkg_check_modules(libzip REQUIRED IMPORTED_TARGET libzip>=1.7)
add_library(sartor_core
  src/capture.cpp
  src/command.cpp
  src/customer_data.cpp
  src/demo.cpp
  src/derivation.cpp
  src/edits.cpp
  src/measurement_drawing.cpp
  src/measurement_report.cpp
  src/measurement_request.cpp
  src/pattern_export.cpp
  src/pattern_operations.cpp
  src/project.cpp
  src/project_file.cpp
  src/project_json.cpp
  src/project_object.cpp
  src/project_operations.cpp
  src/recompute.cpp
  src/recovery.cpp
  src/schema_migration.cpp
  src/tape.cpp
  src/turntable_calibration.cpp
  src/section_measurement.cpp
  src/workflow.cpp
  src/zip_archive.cpp)
add_library(sartor::core ALIAS sartor_core)
target_include_directories(sartor_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${SARTOR_BUILD_INFO_DIR}>)
target_link_libraries(sartor_core
  PUBLIC sartor::geom sartor::scan
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::libzip
  PRIVATE sartor::warnings)
