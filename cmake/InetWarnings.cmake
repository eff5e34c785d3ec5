# inet_set_warnings(target): the project's warning set; errors when INET_WERROR is on (CI).
function(inet_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wcast-align -Woverloaded-virtual -Wno-deprecated-enum-enum-conversion)
  if(INET_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
