# GUI tests with QTest, under Xvfb (./test.sh starts it where there is no display).
add_executable(test_main_window test_main_window.cpp)
set_target_properties(test_main_window PROPERTIES AUTOMOC ON)
target_link_libraries(test_main_window PRIVATE sartor::warnings sartor_gui_lib Qt5::Test)
target_compile_definitions(test_main_window PRIVATE SARTOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
add_test(NAME gui.main_window COMMAND test_main_window)
set_tests_properties(gui.main_window PROPERTIES LABELS gui TIMEOUT 300)

add_executable(test_workstation test_workstation.cpp)
set_target_properties(test_workstation PROPERTIES AUTOMOC ON)
add_dependencies(test_workstation sartor_cli)
target_link_libraries(test_workstation PRIVATE sartor::warnings sartor_gui_lib Qt5::Test)
# The turntable's calibration renders its board with the scan tests' helpers.
target_include_directories(test_workstation PRIVATE ${PROJECT_SOURCE_DIR}/tests/scan)
target_compile_definitions(test_workstation PRIVATE
  SARTOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  SARTOR_CLI="$<TARGET_FILE:sartor_cli>")
add_test(NAME gui.workstation COMMAND test_workstation)
set_tests_properties(gui.workstation PROPERTIES LABELS gui TIMEOUT 300)
