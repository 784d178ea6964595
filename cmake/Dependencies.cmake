# All third-party packages, each from Debian (scripts/install-deps.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(Qhull REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(embree 3 REQUIRED)

find_package(mujoco REQUIRED)
# Debian's mujoco target lists /usr/include/libqhull_r/ (libqhull-dev, installed) as an include dir.

# OSMesa (Mesa's off-screen OpenGL). No libGL may be linked: it would shadow OSMesa's entry points.
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
add_library(OSMesa::OSMesa UNKNOWN IMPORTED)
set_target_properties(OSMesa::OSMesa PROPERTIES
  IMPORTED_LOCATION "${OSMESA_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${OSMESA_INCLUDE_DIR}")

# GeographicLib ships only a Find module outside CMake's path: wrap the library in a target.
find_library(GEOGRAPHICLIB_LIBRARY GeographicLib REQUIRED)
find_path(GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/LocalCartesian.hpp REQUIRED)
add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
set_target_properties(GeographicLib::GeographicLib PROPERTIES
  IMPORTED_LOCATION "${GEOGRAPHICLIB_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${GEOGRAPHICLIB_INCLUDE_DIR}")

if(GROVE_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(GROVE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
