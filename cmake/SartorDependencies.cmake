# Every dependency comes from Debian 12 packages (packaging/debian-packages.txt), found the
# modern way: imported targets from config files, pkg-config where Debian ships no config.
# ../shared/STACK.md-style notes on each trap are kept beside the call that avoids it.

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# CGAL is header-only; its heavy templates live in a few .cpp files of libgeom, never in a header.
find_package(CGAL 5.5 REQUIRED)
# Hole fairing solves a sparse system through CGAL's Eigen support.
include(CGAL_Eigen3_support)

# Debian's tinygltf is a compiled shared library with nlohmann-json and stb inside:
# never define TINYGLTF_IMPLEMENTATION.
# nanoflann (header-only): the k-d tree of ICP's nearest neighbours.
find_package(nanoflann REQUIRED)
find_package(TinyGLTF REQUIRED)
# tinyobjloader keeps OBJ groups (CGAL's OBJ reader drops them); the _double target.
find_package(tinyobjloader REQUIRED)
# tinyxml2 reads and writes the Seamly2D / Valentina measurement files (.vit, .vst).
find_package(tinyxml2 9 REQUIRED)

# OpenSubdiv: Debian's config references a missing libosdCPU.a, so make the target by hand.
find_path(OpenSubdiv_INCLUDE_DIR opensubdiv/version.h REQUIRED)
find_library(OpenSubdiv_CPU_LIBRARY NAMES osdCPU REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
add_library(sartor_opensubdiv SHARED IMPORTED)
set_target_properties(sartor_opensubdiv PROPERTIES
  IMPORTED_LOCATION ${OpenSubdiv_CPU_LIBRARY}
  INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${OpenSubdiv_INCLUDE_DIR}
  INTERFACE_LINK_LIBRARIES OpenMP::OpenMP_CXX)
add_library(OpenSubdiv::osdCPU ALIAS sartor_opensubdiv)
file(STRINGS ${OpenSubdiv_INCLUDE_DIR}/opensubdiv/version.h _osd_version_lines
     REGEX "#define OPENSUBDIV_VERSION_(MAJOR|MINOR|PATCH) ")
set(OpenSubdiv_VERSION "")
foreach(_line IN LISTS _osd_version_lines)
  string(REGEX MATCH "[0-9]+$" _part "${_line}")
  string(APPEND OpenSubdiv_VERSION ".${_part}")
endforeach()
string(SUBSTRING "${OpenSubdiv_VERSION}" 1 -1 OpenSubdiv_VERSION)

# OpenCV: the config exists only with libopencv-dev; name the modules used.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)

# OpenNI2: pkg-config only; the build tree's private copy with its driver folder in
# SartorOpenNI2.cmake (sartor::openni2).
pkg_check_modules(OpenNI2 REQUIRED IMPORTED_TARGET libopenni2)
include(SartorOpenNI2)

find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

if(SARTOR_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Test)
  # Always name COMPONENTS: without them VTK's config looks for MPI.
  set(SARTOR_VTK_MODULES
    CommonCore CommonDataModel CommonColor FiltersCore FiltersSources
    InteractionStyle InteractionWidgets RenderingCore RenderingOpenGL2 RenderingFreeType
    RenderingAnnotation IOImage GUISupportQt)
  find_package(VTK 9.1 REQUIRED COMPONENTS ${SARTOR_VTK_MODULES})
endif()

if(SARTOR_BUILD_TESTS)
  find_package(GTest 1.12 REQUIRED)
  include(GoogleTest)
endif()
if(SARTOR_BUILD_BENCHMARKS)
  find_package(benchmark 1.7 REQUIRED)
endif()
