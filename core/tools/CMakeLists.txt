add_library(inet_valuewriter STATIC ValueWriter.cpp)
target_include_directories(inet_valuewriter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(inet_valuewriter PUBLIC LogicNet PRIVATE opencv_imgcodecs)
set_target_properties(inet_valuewriter PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(TARGET LogicNetCloudFiles)
  target_compile_definitions(inet_valuewriter PRIVATE INET_HAVE_PCL)
  target_link_libraries(inet_valuewriter PRIVATE LogicNetCloudFiles)
endif()
inet_set_warnings(inet_valuewriter)

add_executable(inet-run inet-run.cpp)
target_link_libraries(inet-run PRIVATE LogicNet inet_valuewriter)
inet_set_warnings(inet-run)

add_executable(inet-inspect inet-inspect.cpp)
target_link_libraries(inet-inspect PRIVATE LogicNet)
inet_set_warnings(inet-inspect)

install(TARGETS inet-run inet-inspect RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
