if(NOT TARGET LogicNetRemote)
  return()
endif()
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
# The remote engine: server and client in one process, and across processes (inet-run --serve).
# The messages' classes come from LogicNetRemote itself (linking the generated objects twice
# would register the protocol twice): only their headers are added here.
inet_add_block_tests(inet_remote_tests SOURCES TestRemote.cpp TestRemoteCodec.cpp
  LIBRARIES LogicNetRemote LogicNetPointCloud LogicNetRobot gRPC::grpc++ protobuf::libprotobuf)
target_include_directories(inet_remote_tests SYSTEM PRIVATE $<TARGET_PROPERTY:LogicNetRemoteProto,INTERFACE_INCLUDE_DIRECTORIES>)
target_include_directories(inet_remote_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/remote/src)
add_dependencies(inet_remote_tests inet_io inet_imgproc inet_segmentation inet_robot)

# Engines in processes of their own (logicnet/ChildEngine.h): crashes, hangs, memory limits.
inet_add_block_tests(inet_isolation_tests SOURCES TestChildEngine.cpp LIBRARIES LogicNetRemote)

add_executable(inet_remote_watch_client WatchClient.cpp)
target_link_libraries(inet_remote_watch_client PRIVATE LogicNetRemote)
inet_set_warnings(inet_remote_watch_client)
inet_add_block_tests(inet_remote_process_tests SOURCES TestRemoteProcess.cpp LIBRARIES LogicNetRemote)
target_compile_definitions(inet_remote_process_tests PRIVATE
  INET_REMOTE_WATCH_CLIENT="$<TARGET_FILE:inet_remote_watch_client>")
add_dependencies(inet_remote_process_tests inet_remote_watch_client inet_io inet_imgproc inet_segmentation)

# The Python modules of the protocol, for the example client of docs/remote.md.
find_program(INET_GRPC_PYTHON_PLUGIN grpc_python_plugin)
if(INET_GRPC_PYTHON_PLUGIN)
  set(_py ${CMAKE_CURRENT_BINARY_DIR}/python)
  add_custom_command(
    OUTPUT ${_py}/engine_pb2.py ${_py}/engine_pb2_grpc.py
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_py}
    COMMAND protobuf::protoc --proto_path=${PROJECT_SOURCE_DIR}/core/remote/proto --python_out=${_py} --grpc_out=${_py}
            --plugin=protoc-gen-grpc=${INET_GRPC_PYTHON_PLUGIN} ${PROJECT_SOURCE_DIR}/core/remote/proto/engine.proto
    DEPENDS ${PROJECT_SOURCE_DIR}/core/remote/proto/engine.proto
    COMMENT "Generating the engine protocol's Python modules")
  add_custom_target(inet_remote_python DEPENDS ${_py}/engine_pb2.py ${_py}/engine_pb2_grpc.py)
  add_dependencies(inet_remote_process_tests inet_remote_python)
  target_compile_definitions(inet_remote_process_tests PRIVATE INET_REMOTE_PYTHON_DIR="${_py}")
endif()

# Loopback figures of the service against the same nets run locally (docs/performance.md).
if(INET_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(inet_remote_bench BenchRemote.cpp BenchIsolated.cpp)
  target_include_directories(inet_remote_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/bench)
  target_link_libraries(inet_remote_bench PRIVATE LogicNet LogicNetVision LogicNetRemote benchmark::benchmark)
  target_compile_definitions(inet_remote_bench PRIVATE INET_TEST_PLUGIN_DIR="${INET_TEST_PLUGIN_DIR}"
    INET_SOURCE_DIR="${PROJECT_SOURCE_DIR}" INET_RUN="$<TARGET_FILE:inet-run>")
  add_dependencies(inet_remote_bench inet_testblocks inet_segmentation inet_io inet_imgproc inet-run)
  inet_set_warnings(inet_remote_bench)
  add_test(NAME Bench.RemoteSmoke COMMAND inet_remote_bench --benchmark_min_time=0.01)
  set_tests_properties(Bench.RemoteSmoke PROPERTIES ENVIRONMENT "${INET_TEST_ENV}" TIMEOUT 300)
endif()
