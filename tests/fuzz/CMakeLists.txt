# libFuzzer harnesses of every reader of outside bytes, built by the 'fuzz' preset (clang 14,
# AddressSanitizer and UndefinedBehaviorSanitizer); tests/fuzz/run-fuzzers.sh runs each for a
# bounded time from a seed corpus of the shipped files and the malformed ones of the tests.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "INET_BUILD_FUZZERS needs clang (the 'fuzz' preset)")
endif()
add_custom_target(inet_fuzzers)
function(inet_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBRARIES;INCLUDES" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${F_INCLUDES})
  target_link_libraries(${name} PRIVATE ${F_LIBRARIES})
  add_dependencies(inet_fuzzers ${name})
endfunction()

inet_add_fuzzer(fuzz_net SOURCES FuzzNetFile.cpp LIBRARIES LogicNet)
inet_add_fuzzer(fuzz_camera SOURCES FuzzCameraFile.cpp LIBRARIES LogicNetVision)
if(TARGET LogicNetCloudFiles)
  inet_add_fuzzer(fuzz_cloud SOURCES FuzzCloudFile.cpp LIBRARIES LogicNetCloudFiles)
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(INET_FUZZ_URDFDOM IMPORTED_TARGET urdfdom)
pkg_check_modules(INET_FUZZ_ASSIMP IMPORTED_TARGET assimp)
if(INET_FUZZ_URDFDOM_FOUND AND INET_FUZZ_ASSIMP_FOUND)
  inet_add_fuzzer(fuzz_urdf SOURCES FuzzUrdf.cpp ${PROJECT_SOURCE_DIR}/plugins/robot/UrdfLoader.cpp
    INCLUDES ${PROJECT_SOURCE_DIR}/plugins/robot
    LIBRARIES LogicNet LogicNetRobot PkgConfig::INET_FUZZ_URDFDOM PkgConfig::INET_FUZZ_ASSIMP tinyxml2::tinyxml2)
endif()
if(TARGET LogicNetRemote)
  inet_add_fuzzer(fuzz_remote SOURCES FuzzRemoteUpdate.cpp
    INCLUDES ${PROJECT_SOURCE_DIR}/core/remote/src $<TARGET_PROPERTY:LogicNetRemoteProto,INTERFACE_INCLUDE_DIRECTORIES>
    LIBRARIES LogicNetRemote LogicNetVision)
  find_package(Protobuf REQUIRED)
  target_link_libraries(fuzz_remote PRIVATE protobuf::libprotobuf)
endif()
if(TARGET inet_bag_ros1)
  # The recordings reader (plugins/bag/RosBag.cpp and plugins/ros1, C++17 like the plug-in's build).
  find_package(rosbag_storage REQUIRED)
  inet_add_fuzzer(fuzz_bag SOURCES FuzzBag.cpp $<TARGET_OBJECTS:inet_bag_ros1>
    INCLUDES ${PROJECT_SOURCE_DIR}/plugins/bag
    LIBRARIES inet_ros1_messages ${rosbag_storage_LIBRARIES})
  set_target_properties(fuzz_bag PROPERTIES CXX_STANDARD 17)
endif()
