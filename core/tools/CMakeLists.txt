add_executable(inet-run inet-run.cpp)
target_link_libraries(inet-run PRIVATE LogicNet LogicNetVision)
inet_set_warnings(inet-run)

add_executable(inet-inspect inet-inspect.cpp)
target_link_libraries(inet-inspect PRIVATE LogicNet LogicNetVision)
inet_set_warnings(inet-inspect)

install(TARGETS inet-run inet-inspect RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
