# OpenNI2 for the build tree: a private runtime that finds the project's own drivers.
#
# OpenNI 2.2 loads drivers from one folder only: "OpenNI2/Drivers" below the folder of the
# libOpenNI2.so it was loaded from (the folder is found with dladdr), unless the Repository key
# of /etc/openni2/OpenNI.ini says otherwise — and that file's path is compiled into Debian's
# library. It loads every file there named lib*.so.0 as a driver. So the build makes, at
# configure time, writing nothing outside the build folder:
#
#   <build>/openni2/libOpenNI2.so.0                     a copy of the system's library
#   <build>/openni2/OpenNI2/Drivers/libSartorSynth.so.0 the synthetic sensor's driver (built)
#   <build>/openni2/OpenNI2/Drivers/libOniFile.so.0     -> the system's .oni player
#   <build>/openni2/OpenNI2/Drivers/libPS1080.so.0      -> the system's PrimeSense driver
#   <build>/openni2/OpenNI2/Drivers/libPSLink.so.0      -> the system's PrimeSense Link driver
#   <build>/openni2/OpenNI2/Drivers/<extra>.so.0        -> drivers of SARTOR_OPENNI2_EXTRA_DRIVERS
#
# and every target that links sartor::openni2 links that copy with a build-tree RUNPATH to
# <build>/openni2, so that the binaries and tests load the private library and its drivers
# without installing anything (Debian's Dummy driver is left out: it keeps delivering frames
# after its stream is closed). A copy, not a link: dladdr would report a link's own folder too,
# but a copy keeps working if the system's library is upgraded under a running build.
#
# Vendor drivers (Orbbec's Astra ships liborbbec.so for OpenNI 2.2) are added by naming their
# folders in SARTOR_OPENNI2_EXTRA_DRIVERS: each lib*.so or lib*.so.0 there is linked into the
# private Drivers folder under a lib*.so.0 name. OpenNI2 offers no call to add a driver folder
# at run time; a program started with $SARTOR_OPENNI2_DRIVERS (folders, ':'-separated) links
# theirs into the same private folder before OpenNI2 starts (sartor::scan::OpenNIRuntime), where
# they stay until the next configure makes the folder's links afresh.

find_library(SARTOR_SYSTEM_OPENNI2 NAMES libOpenNI2.so.0 OpenNI2 HINTS ${OpenNI2_LIBRARY_DIRS} REQUIRED)
get_filename_component(_oni_real "${SARTOR_SYSTEM_OPENNI2}" REALPATH)
get_filename_component(_oni_system_dir "${_oni_real}" DIRECTORY)
set(SARTOR_SYSTEM_OPENNI2_DRIVERS "${_oni_system_dir}/OpenNI2/Drivers" CACHE PATH "The system's OpenNI2 driver folder")
set(SARTOR_OPENNI2_EXTRA_DRIVERS "" CACHE STRING "Folders of further OpenNI2 drivers (e.g. Orbbec's), ;-separated")

set(SARTOR_OPENNI2_RUNTIME_DIR "${PROJECT_BINARY_DIR}/openni2")
set(SARTOR_OPENNI2_DRIVERS_DIR "${SARTOR_OPENNI2_RUNTIME_DIR}/OpenNI2/Drivers")
file(MAKE_DIRECTORY "${SARTOR_OPENNI2_DRIVERS_DIR}")
file(COPY_FILE "${_oni_real}" "${SARTOR_OPENNI2_RUNTIME_DIR}/libOpenNI2.so.0" ONLY_IF_DIFFERENT)

function(_sartor_link_openni2_driver source name)
  set(link "${SARTOR_OPENNI2_DRIVERS_DIR}/${name}")
  if(IS_SYMLINK "${link}" OR EXISTS "${link}")
    file(REMOVE "${link}")
  endif()
  file(CREATE_LINK "${source}" "${link}" SYMBOLIC)
endfunction()

# Links are made afresh at each configure: a folder taken out of SARTOR_OPENNI2_EXTRA_DRIVERS
# leaves none behind (the synthetic driver, a built file, is no link).
file(GLOB _old_links "${SARTOR_OPENNI2_DRIVERS_DIR}/*")
foreach(_old IN LISTS _old_links)
  if(IS_SYMLINK "${_old}")
    file(REMOVE "${_old}")
  endif()
endforeach()

foreach(_driver OniFile PS1080 PSLink)
  if(EXISTS "${SARTOR_SYSTEM_OPENNI2_DRIVERS}/lib${_driver}.so.0")
    _sartor_link_openni2_driver("${SARTOR_SYSTEM_OPENNI2_DRIVERS}/lib${_driver}.so.0" "lib${_driver}.so.0")
  else()
    message(WARNING "OpenNI2: the system has no ${_driver} driver in ${SARTOR_SYSTEM_OPENNI2_DRIVERS}")
  endif()
endforeach()
foreach(_folder IN LISTS SARTOR_OPENNI2_EXTRA_DRIVERS)
  file(GLOB _extra "${_folder}/lib*.so" "${_folder}/lib*.so.0")
  if(NOT _extra)
    message(WARNING "OpenNI2: no driver (lib*.so, lib*.so.0) in SARTOR_OPENNI2_EXTRA_DRIVERS folder ${_folder}")
  endif()
  foreach(_file IN LISTS _extra)
    get_filename_component(_name "${_file}" NAME)
    string(REGEX REPLACE "\\.so(\\.0)?$" ".so.0" _name "${_name}")
    _sartor_link_openni2_driver("${_file}" "${_name}")
    message(STATUS "OpenNI2: extra driver ${_name} from ${_folder}")
  endforeach()
endforeach()

# The private library as a target; CMake gives its users a build RUNPATH to its folder.
add_library(sartor_openni2 SHARED IMPORTED GLOBAL)
set_target_properties(sartor_openni2 PROPERTIES
  IMPORTED_LOCATION "${SARTOR_OPENNI2_RUNTIME_DIR}/libOpenNI2.so.0"
  IMPORTED_SONAME libOpenNI2.so.0
  INTERFACE_INCLUDE_DIRECTORIES "${OpenNI2_INCLUDE_DIRS}")
add_library(sartor::openni2 ALIAS sartor_openni2)
