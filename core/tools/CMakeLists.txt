add_executable(inet-run inet-run.cpp)
target_link_libraries(inet-run PRIVATE LogicNet LogicNetVision ${CMAKE_DL_LIBS})
# --serve loads LogicNetRemote when asked (gRPC would cost every start-up about 15 ms): the
# header's options only, and the library built with the tool.
target_include_directories(inet-run PRIVATE ${PROJECT_SOURCE_DIR}/core/remote/include)
add_dependencies(inet-run LogicNetRemote)
inet_set_warnings(inet-run)

add_executable(inet-inspect inet-inspect.cpp)
target_link_libraries(inet-inspect PRIVATE LogicNet LogicNetVision)
inet_set_warnings(inet-inspect)

install(TARGETS inet-run inet-inspect RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
