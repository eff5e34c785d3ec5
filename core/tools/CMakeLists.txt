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

# Describes one plug-in in a process of its own for PluginManager (core/src/PluginScan.cpp),
# which looks for it in imagenets/ beside the LogicNet library, where the plug-ins folder is.
add_executable(inet-plugin-scan inet-plugin-scan.cpp)
target_link_libraries(inet-plugin-scan PRIVATE LogicNet)
set_target_properties(inet-plugin-scan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/imagenets
  INSTALL_RPATH "$ORIGIN/..")
inet_set_warnings(inet-plugin-scan)
# (Built with every plug-in: cmake/InetPlugin.cmake. Without it, plug-ins load in the process.)
add_dependencies(inet-run inet-plugin-scan)
add_dependencies(inet-inspect inet-plugin-scan)

install(TARGETS inet-run inet-inspect RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS inet-plugin-scan RUNTIME DESTINATION ${CMAKE_INSTALL_LIBDIR}/imagenets)
