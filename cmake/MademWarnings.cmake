# Warning flags for project targets (not for third-party code).
function(madem_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                         -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
                         -Woverloaded-virtual -Wconversion -Wno-sign-conversion)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # clang reports an `omp simd` loop its vectoriser declines (the neighbour list's rebuild
    # test): a missed optimisation, not a defect
    target_compile_options(${target} PRIVATE -Wno-pass-failed)
  endif()
  if(MADEM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(MADEM_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
endfunction()
