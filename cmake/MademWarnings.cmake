# Warning flags for project targets (not for third-party code).
function(madem_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                         -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
                         -Woverloaded-virtual -Wconversion -Wno-sign-conversion)
  if(MADEM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(MADEM_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
endfunction()
