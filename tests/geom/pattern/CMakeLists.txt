# The 2D pattern model: pieces, seam allowances against exact offsets, validation, JSON
# (checked against resources/pattern.schema.json by Python's jsonschema where installed).
sartor_add_gtest(test_pattern unit
  test_pattern_json.cpp
  test_pattern_validation.cpp
  test_piece.cpp
  test_seam_allowance.cpp)
target_link_libraries(test_pattern PRIVATE sartor::geom nlohmann_json::nlohmann_json)
