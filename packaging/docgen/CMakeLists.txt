# Build-time documents made from the programs themselves:
#   cli-commands.tsv   `contourlab-cli --commands` (the command table of app/cli/main.cpp)
#   contourlab-cli.1, contourlab.1   man pages from docs/man/*.1.md (+ the table), and
#                      their gzip -9n copies, which are what gets installed (Debian policy)
#   contourlab-cli.bash  bash completion from completion/contourlab-cli.bash.in (+ the table)
# contourlab-docgen is a small host tool (docgen.cpp, standard C++ only).
add_executable(contourlab-docgen docgen.cpp)
contourlab_warnings(contourlab-docgen)

find_program(CONTOURLAB_GZIP gzip REQUIRED)
string(TIMESTAMP CONTOURLAB_MAN_DATE "%Y-%m-%d" UTC)  # honours SOURCE_DATE_EPOCH

set(gen ${PROJECT_BINARY_DIR}/generated)
set(table ${gen}/cli-commands.tsv)
add_custom_command(OUTPUT ${table}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}/man
  COMMAND $<TARGET_FILE:contourlab-cli> --commands > ${table}
  DEPENDS contourlab-cli
  COMMENT "contourlab-cli --commands")

set(outputs ${table})
foreach(page contourlab-cli contourlab)
  set(src ${PROJECT_SOURCE_DIR}/docs/man/${page}.1.md)
  set(out ${gen}/man/${page}.1)
  add_custom_command(OUTPUT ${out} ${out}.gz
    COMMAND contourlab-docgen man ${src} ${table} ${CONTOURLAB_VERSION} ${CONTOURLAB_MAN_DATE} ${out}
    COMMAND ${CONTOURLAB_GZIP} -9n -c ${out} > ${out}.gz
    DEPENDS contourlab-docgen ${src} ${table}
    COMMENT "man page ${page}.1")
  list(APPEND outputs ${out} ${out}.gz)
endforeach()

set(bash_src ${PROJECT_SOURCE_DIR}/completion/contourlab-cli.bash.in)
set(bash_out ${gen}/completion/contourlab-cli)
add_custom_command(OUTPUT ${bash_out}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}/completion
  COMMAND contourlab-docgen bash ${bash_src} ${table} ${bash_out}
  DEPENDS contourlab-docgen ${bash_src} ${table}
  COMMENT "bash completion of contourlab-cli")
list(APPEND outputs ${bash_out})

add_custom_target(contourlab-docs ALL DEPENDS ${outputs})

install(FILES ${gen}/man/contourlab-cli.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
if(CONTOURLAB_BUILD_GUI)
  install(FILES ${gen}/man/contourlab.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
install(FILES ${bash_out} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
