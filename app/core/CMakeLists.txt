# sartor::core — the document model and the operations the CLI and GUI share. No Qt, no VTK.
add_library(sartor_core
  src/demo.cpp
  src/measurement_request.cpp
  src/section_measurement.cpp)
add_library(sartor::core ALIAS sartor_core)
target_include_directories(sartor_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${SARTOR_BUILD_INFO_DIR}>)
target_link_libraries(sartor_core
  PUBLIC sartor::geom sartor::scan
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE sartor::warnings)
