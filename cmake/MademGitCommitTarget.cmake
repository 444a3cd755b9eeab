# madem_add_git_commit_header(TARGET): before TARGET compiles, (re)generate
# ${CMAKE_BINARY_DIR}/generated/madem_git_commit.h from the source tree's current commit.
function(madem_add_git_commit_header target source_dir fallback)
  set(out_dir ${CMAKE_BINARY_DIR}/generated)
  add_custom_target(${target}_git_commit
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${source_dir} -DOUTPUT=${out_dir}/madem_git_commit.h
            -DFALLBACK=${fallback} -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/MademGitCommit.cmake
    BYPRODUCTS ${out_dir}/madem_git_commit.h
    COMMENT "git commit for provenance")
  add_dependencies(${target} ${target}_git_commit)
  target_include_directories(${target} PRIVATE ${out_dir})
endfunction()
