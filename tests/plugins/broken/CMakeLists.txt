# Plug-ins that must fail to load, each for its own reason. Not installed.
set(dir ${PROJECT_BINARY_DIR}/tests/broken-plugins)
add_library(inet_broken_notaplugin SHARED NotAPlugin.cpp)
set_target_properties(inet_broken_notaplugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${dir})
inet_add_plugin(inet_broken_wrongiid SOURCES WrongIid.cpp OUTPUT_DIR ${dir} NO_INSTALL)
inet_add_plugin(inet_broken_missingsymbol SOURCES MissingSymbol.cpp OUTPUT_DIR ${dir} NO_INSTALL)
inet_add_plugin(inet_broken_throws SOURCES Throws.cpp OUTPUT_DIR ${dir} NO_INSTALL)
# A shared library may have undefined symbols on Linux; make sure this one does.
target_link_options(inet_broken_missingsymbol PRIVATE -Wl,--allow-shlib-undefined -Wl,-z,undefs)
set(INET_BROKEN_PLUGIN_DIR ${dir} PARENT_SCOPE)
