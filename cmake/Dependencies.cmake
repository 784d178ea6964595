# All third-party packages, each from Debian (scripts/install-deps.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(Qhull REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

if(GROVE_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(GROVE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
