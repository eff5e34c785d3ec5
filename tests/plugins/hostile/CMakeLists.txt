# Plug-ins that crash, end the process or hang while they load (tests/core/TestPluginScan.cpp).
# In a folder of their own, apart from every other test's plug-ins. Not installed.
set(dir ${PROJECT_BINARY_DIR}/tests/hostile-plugins)
foreach(how crash exit hang)
  if(how STREQUAL crash)
    set(n 1)
  elseif(how STREQUAL exit)
    set(n 2)
  else()
    set(n 3)
  endif()
  # (One source, three plug-ins: each needs its own moc output, so each its own copy.)
  configure_file(Hostile.cpp ${CMAKE_CURRENT_BINARY_DIR}/${how}/Hostile.cpp COPYONLY)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${how}/hostile.json
    "{\"name\": \"hostile-${how}\", \"version\": \"0.0.1\", \"description\": \"Takes its process down while it loads (${how}).\"}\n")
  inet_add_plugin(inet_hostile_${how} SOURCES ${CMAKE_CURRENT_BINARY_DIR}/${how}/Hostile.cpp OUTPUT_DIR ${dir} NO_INSTALL)
  target_compile_definitions(inet_hostile_${how} PRIVATE HOSTILE_HOW=${n})
endforeach()
set(INET_HOSTILE_PLUGIN_DIR ${dir} PARENT_SCOPE)
