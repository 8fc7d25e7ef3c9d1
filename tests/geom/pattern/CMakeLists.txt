# The 2D pattern model: pieces, seam allowances against exact offsets, validation, JSON
# (checked against resources/pattern.schema.json by Python's jsonschema where installed).
sartor_add_gtest(test_pattern unit
  test_export_dxf.cpp
  test_export_graded.cpp
  test_export_plt.cpp
  test_export_print.cpp
  test_drafting.cpp
  test_grading.cpp
  test_piece_edit.cpp
  test_pattern_json.cpp
  test_pattern_validation.cpp
  test_piece.cpp
  test_seam_allowance.cpp)
target_link_libraries(test_pattern PRIVATE sartor::geom nlohmann_json::nlohmann_json)
# The DXF test runs dxf_check.py (ezdxf) from here.
target_compile_definitions(test_pattern PRIVATE SARTOR_PATTERN_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
