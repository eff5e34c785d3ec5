cmake_minimum_required(VERSION 3.25)
project(ImageNets VERSION 0.1.0 DESCRIPTION "Image processing as function-block networks" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(INET_WERROR "Treat compiler warnings as errors" OFF)
option(INET_BUILD_TESTS "Build the test suites" ON)
option(INET_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(INET_BUILD_DESIGNER "Build the ImageNet Designer (Qt Widgets)" ON)
option(INET_BUILD_FUZZERS "Build the libFuzzer harnesses of the file readers (clang, the 'fuzz' preset)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(InetWarnings)
include(InetCcache)

# One layout for the build tree and the install tree: bin/, lib/, lib/imagenets/plugins/.
# The core finds its plug-ins relative to its own location, so neither needs an environment variable.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(INET_PLUGIN_SUBDIR ${CMAKE_INSTALL_LIBDIR}/imagenets/plugins)
set(INET_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/imagenets/plugins)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Qt6 only. OpenCV components are listed one by one: highgui, cvv and ccalib link Qt5.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs videoio video calib3d features2d objdetect photo xphoto aruco ximgproc wechat_qrcode bgsegm saliency img_hash)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(tinyxml2 REQUIRED)

include(InetPlugin)

add_custom_target(inet_plugins)
add_subdirectory(core)
add_subdirectory(plugins)
if(INET_BUILD_DESIGNER)
  add_subdirectory(designer)
endif()

if(INET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(INET_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

include(InetPackage)
