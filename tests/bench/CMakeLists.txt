# Benchmarks (Google Benchmark): each prints its figures and, where an issue names a peer,
# the peer's figure from the same run and the ratio. CTest label `bench`; ./test.sh skips
# them, `ctest -L bench` runs them.
function(sartor_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sartor::warnings benchmark::benchmark)
  add_test(NAME bench.${name} COMMAND ${name} --benchmark_counters_tabular=true)
  set_tests_properties(bench.${name} PROPERTIES LABELS bench TIMEOUT 1800)
endfunction()

sartor_add_benchmark(bench_subdivision bench_subdivision.cpp)
target_link_libraries(bench_subdivision PRIVATE sartor::geom)

sartor_add_benchmark(bench_nurbs_surface bench_nurbs_surface.cpp)
target_link_libraries(bench_nurbs_surface PRIVATE sartor::geom sartor::occt_oracle)

sartor_add_benchmark(bench_nurbs_curve bench_nurbs_curve.cpp)
target_link_libraries(bench_nurbs_curve PRIVATE sartor::geom sartor::occt_oracle)

sartor_add_benchmark(bench_sections bench_sections.cpp)
target_link_libraries(bench_sections PRIVATE sartor::geom nlohmann_json::nlohmann_json)
target_compile_definitions(bench_sections PRIVATE
  SARTOR_PEERS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/peers"
  SARTOR_BENCH_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")

sartor_add_benchmark(bench_body_measurement bench_body_measurement.cpp)
target_link_libraries(bench_body_measurement PRIVATE sartor::geom)
target_compile_definitions(bench_body_measurement PRIVATE SARTOR_SHARED_DATA_DIR="${SARTOR_SHARED_DATA_DIR}")

sartor_add_benchmark(bench_mannequin bench_mannequin.cpp)
target_link_libraries(bench_mannequin PRIVATE sartor::geom)

sartor_add_benchmark(bench_pattern bench_pattern.cpp)
target_link_libraries(bench_pattern PRIVATE sartor::geom)

sartor_add_benchmark(bench_synthetic_sensor bench_synthetic_sensor.cpp)
target_link_libraries(bench_synthetic_sensor PRIVATE sartor::scan sartor::geom)

sartor_add_benchmark(bench_depth_points bench_depth_points.cpp)
target_link_libraries(bench_depth_points PRIVATE sartor::scan sartor::geom)

sartor_add_benchmark(bench_tsdf bench_tsdf.cpp)
target_link_libraries(bench_tsdf PRIVATE sartor::scan sartor::geom nlohmann_json::nlohmann_json)
target_include_directories(bench_tsdf PRIVATE ${PROJECT_SOURCE_DIR}/tests/scan)  # the analytic scenes
target_compile_definitions(bench_tsdf PRIVATE
  SARTOR_PEERS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/peers"
  SARTOR_BENCH_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")

sartor_add_benchmark(bench_icp bench_icp.cpp)
target_link_libraries(bench_icp PRIVATE sartor::scan sartor::geom nlohmann_json::nlohmann_json)
target_compile_definitions(bench_icp PRIVATE
  SARTOR_PEERS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/peers"
  SARTOR_BENCH_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")

sartor_add_benchmark(bench_reconstruct bench_reconstruct.cpp)
target_link_libraries(bench_reconstruct PRIVATE sartor::scan sartor::geom nlohmann_json::nlohmann_json)
target_compile_definitions(bench_reconstruct PRIVATE
  SARTOR_PEERS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/peers"
  SARTOR_BENCH_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")

sartor_add_benchmark(bench_project bench_project.cpp)
target_link_libraries(bench_project PRIVATE sartor::core sartor::geom)

if(SARTOR_BUILD_GUI)
  sartor_add_benchmark(bench_first_render bench_first_render.cpp)
  target_link_libraries(bench_first_render PRIVATE sartor_gui_lib)
endif()
