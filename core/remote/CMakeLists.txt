# LogicNetRemote: the engine service (a session's net served over gRPC) and its client. The
# protocol, proto/engine.proto, is installed with the headers so that other programs (Python
# through grpcio, say) can drive a net too.
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_program(INET_GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)

set(_proto ${CMAKE_CURRENT_SOURCE_DIR}/proto/engine.proto)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(_gen_files ${_gen}/engine.pb.cc ${_gen}/engine.pb.h ${_gen}/engine.grpc.pb.cc ${_gen}/engine.grpc.pb.h)
add_custom_command(
  OUTPUT ${_gen_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen}
  COMMAND protobuf::protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR}/proto --cpp_out=${_gen} --grpc_out=${_gen}
          --plugin=protoc-gen-grpc=${INET_GRPC_CPP_PLUGIN} ${_proto}
  DEPENDS ${_proto}
  COMMENT "Generating the engine service's C++ code from engine.proto")

# The generated code and its users, built without our warnings (protoc's output has its own).
add_library(LogicNetRemoteProto OBJECT ${_gen}/engine.pb.cc ${_gen}/engine.grpc.pb.cc)
target_include_directories(LogicNetRemoteProto PUBLIC ${_gen})
target_link_libraries(LogicNetRemoteProto PUBLIC protobuf::libprotobuf gRPC::grpc++)
set_target_properties(LogicNetRemoteProto PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(LogicNetRemote SHARED src/ChildEngine.cpp src/IsolatedRun.cpp src/SharedArena.cpp src/Server.cpp src/Client.cpp src/Codec.cpp src/CloudCodec.cpp src/RemoteValue.cpp src/RobotCodec.cpp
  $<TARGET_OBJECTS:LogicNetRemoteProto>)
add_library(ImageNets::Remote ALIAS LogicNetRemote)
target_include_directories(LogicNetRemote PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(LogicNetRemote SYSTEM PRIVATE ${_gen})
target_link_libraries(LogicNetRemote
  PUBLIC LogicNet
  PRIVATE LogicNetVision LogicNetPointCloud LogicNetRobot opencv_imgcodecs protobuf::libprotobuf gRPC::grpc++)
target_compile_definitions(LogicNetRemote PRIVATE INET_VERSION="${PROJECT_VERSION}")
set_target_properties(LogicNetRemote PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME Remote)
inet_set_warnings(LogicNetRemote)
install(TARGETS LogicNetRemote EXPORT ImageNetsTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/logicnet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${_proto} DESTINATION ${CMAKE_INSTALL_DATADIR}/imagenets/proto)
