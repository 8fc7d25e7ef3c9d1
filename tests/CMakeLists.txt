# Tests: unit tests beside the layer they test, CLI end to end, GUI under Xvfb, benchmarks.
# Labels: unit, cli, gui, bench. ./test.sh runs all but bench, under xvfb-run where no display.

# Where the public data shared with the project lives, if it does (a user's clone has none);
# tests that need it skip with a message where it is absent.
set(SARTOR_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Public test data (optional)")

# OpenCASCADE is a test oracle and benchmark peer only, never linked into the product; found
# here so that its directory-wide compile definitions stay in tests/. No version in the call:
# its version file wants an exact match. Its targets carry no include directories, so
# sartor::occt_oracle adds them (as SYSTEM).
find_package(OpenCASCADE REQUIRED COMPONENTS FoundationClasses ModelingData ModelingAlgorithms)
add_library(sartor_occt INTERFACE)
target_include_directories(sartor_occt SYSTEM INTERFACE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(sartor_occt INTERFACE TKernel TKMath TKG2d TKG3d TKGeomBase TKGeomAlgo)
add_library(sartor::occt_oracle ALIAS sartor_occt)

function(sartor_add_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sartor::warnings GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SARTOR_SHARED_DATA_DIR="${SARTOR_SHARED_DATA_DIR}"
    SARTOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  # A test that hangs fails after 5 minutes instead of holding the whole run.
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} TIMEOUT 300 DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(geom)
add_subdirectory(scan)
add_subdirectory(core)
add_subdirectory(cli)
if(SARTOR_BUILD_GUI)
  add_subdirectory(gui)
endif()
if(SARTOR_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
