# The synthetic sensor as an OpenNI2 driver: libSartorSynth.so.0 in the build tree's private
# OpenNI2 driver folder (see cmake/SartorOpenNI2.cmake), where the private libOpenNI2.so.0
# finds it. Built against Debian's driver API headers (libopenni2-dev); it links libscan and
# libgeom statically and no OpenNI2 library (a driver only answers OpenNI2's calls), and
# exports nothing but the oniDriver* entry points, so that a program that itself links libscan
# keeps its own copy apart.
add_library(sartor_openni_synth MODULE synthetic_driver.cpp)
set_target_properties(sartor_openni_synth PROPERTIES
  PREFIX lib
  OUTPUT_NAME SartorSynth
  SUFFIX .so.0
  LIBRARY_OUTPUT_DIRECTORY "${SARTOR_OPENNI2_DRIVERS_DIR}"
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(sartor_openni_synth SYSTEM PRIVATE ${OpenNI2_INCLUDE_DIRS})
target_link_libraries(sartor_openni_synth PRIVATE sartor::warnings sartor::scan Threads::Threads)
target_link_options(sartor_openni_synth PRIVATE -Wl,--as-needed -Wl,--exclude-libs,ALL -Wl,--no-undefined)
