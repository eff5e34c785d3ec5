# inet_add_plugin(NAME SOURCES src... [LIBRARIES lib...] [OUTPUT_DIR dir] [NO_INSTALL])
#
# Builds an ImageNets plug-in: a Qt plug-in (MODULE library) that links LogicNet and
# lands in lib/imagenets/plugins of the build tree and of the install tree, where the
# core finds it without any environment variable. The plug-in's JSON metadata file must
# be named NAME.json and sit beside its sources (Q_PLUGIN_METADATA(... FILE "NAME.json")).
function(inet_add_plugin name)
  cmake_parse_arguments(P "NO_INSTALL" "OUTPUT_DIR" "SOURCES;LIBRARIES" ${ARGN})
  add_library(${name} MODULE ${P_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
  if(TARGET LogicNet)
    target_link_libraries(${name} PRIVATE LogicNet ${P_LIBRARIES})
  else()
    target_link_libraries(${name} PRIVATE ImageNets::LogicNet ${P_LIBRARIES})
  endif()
  # Keep every library listed, used symbol or not: ImageNets::Vision registers the data types
  # (image, points, camera, ...) when it is loaded, and a plug-in whose blocks only name them
  # calls none of its functions. Dropped "as needed", a plug-in loaded alone would fail.
  target_link_options(${name} PRIVATE "LINKER:--no-as-needed")
  if(COMMAND inet_set_warnings)
    inet_set_warnings(${name})
  endif()
  if(NOT P_OUTPUT_DIR AND DEFINED INET_PLUGIN_OUTPUT_DIR)
    set(P_OUTPUT_DIR ${INET_PLUGIN_OUTPUT_DIR})
  endif()
  if(P_OUTPUT_DIR)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${P_OUTPUT_DIR})
  endif()
  set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
  if(NOT P_NO_INSTALL AND DEFINED INET_PLUGIN_SUBDIR)
    install(TARGETS ${name} LIBRARY DESTINATION ${INET_PLUGIN_SUBDIR})
  endif()
  # The program that describes a plug-in in a process of its own (PluginManager), built with them.
  if(TARGET inet-plugin-scan)
    add_dependencies(${name} inet-plugin-scan)
  endif()
  # The product's plug-ins, so that `cmake --build . --target inet_plugins` builds them all.
  if(NOT P_NO_INSTALL AND TARGET inet_plugins)
    add_dependencies(inet_plugins ${name})
  endif()
endfunction()
