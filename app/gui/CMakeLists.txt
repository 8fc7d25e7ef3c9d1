# sartor — the Qt 5 Widgets + VTK 9 workstation. Holds no geometry algorithm.
add_library(sartor_gui_lib STATIC
  about_dialog.cpp
  background_job.cpp
  body_viewport.cpp
  capture_wizard.cpp
  main_window.cpp
  main_window_pattern.cpp
  main_window_project.cpp
  measurements_panel.cpp
  pattern_view.cpp
  mesh_to_vtk.cpp
  project_document.cpp
  project_tree.cpp
  properties_panel.cpp)
set_target_properties(sartor_gui_lib PROPERTIES AUTOMOC ON)
target_include_directories(sartor_gui_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sartor_gui_lib
  PUBLIC sartor::core Qt5::Widgets ${VTK_LIBRARIES}
  PRIVATE sartor::warnings)
vtk_module_autoinit(TARGETS sartor_gui_lib MODULES ${VTK_LIBRARIES})

add_executable(sartor main.cpp)
target_link_libraries(sartor PRIVATE sartor::warnings sartor_gui_lib)
