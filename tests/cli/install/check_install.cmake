# Installs BUILD into PREFIX and checks the installed tree works on its own: the
# files a desktop and a shell need are there, the installed CLI runs an installed
# example and prints its version, and with -DRUN_GUI=ON the installed GUI (under the
# X server this test is run with) opens an installed preset and saves a screenshot.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${PREFIX}"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}): ${err}")
endif()
set(expect bin/contourlab-cli share/contourlab/scenarios/default.json
    share/contourlab/scenarios/examples/pocket.ngc share/contourlab/data/cutting_tests_lee1998.csv
    share/contourlab/help/user-guide.md share/man/man1/contourlab-cli.1.gz
    share/bash-completion/completions/contourlab-cli share/mime/packages/contourlab.xml
    share/doc/contourlab/copyright share/doc/contourlab/changelog.Debian.gz
    share/icons/hicolor/scalable/apps/contourlab.svg)
if(GUI)
  list(APPEND expect bin/contourlab share/applications/contourlab.desktop share/man/man1/contourlab.1.gz
       share/metainfo/io.github.contourlab.metainfo.xml share/icons/hicolor/48x48/apps/contourlab.png)
endif()
# Every picture the installed guide shows is installed beside it.
file(READ "${PREFIX}/share/contourlab/help/user-guide.md" guide)
string(REGEX MATCHALL "\\(images/[^)]+\\)" pictures "${guide}")  # no ']' in a CMake list
if(NOT pictures)
  message(FATAL_ERROR "the installed user guide shows no picture")
endif()
foreach(p ${pictures})
  string(REGEX REPLACE "^\\((.*)\\)$" "\\1" p "${p}")
  list(APPEND expect "share/contourlab/help/${p}")
endforeach()
foreach(f ${expect})
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
# Nothing from the build or source tree may be needed: run from an empty folder.
file(MAKE_DIRECTORY "${PREFIX}/cwd")
execute_process(COMMAND "${PREFIX}/bin/contourlab-cli" --version WORKING_DIRECTORY "${PREFIX}/cwd"
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^contourlab-cli ${VERSION}")
  message(FATAL_ERROR "installed contourlab-cli --version: exit ${rc}, '${out}' (want ${VERSION})")
endif()
execute_process(COMMAND "${PREFIX}/bin/contourlab-cli" run
                        "${PREFIX}/share/contourlab/scenarios/examples/gcode_pocket.json" --out "${PREFIX}/run" --quiet
                WORKING_DIRECTORY "${PREFIX}/cwd" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${PREFIX}/run/metrics.json")
  message(FATAL_ERROR "installed contourlab-cli run failed (${rc}): ${err}")
endif()
# ballbar.pdf comes from a module the installed CLI finds in LIBDIR/contourlab.
if(GUI)
  execute_process(COMMAND "${PREFIX}/bin/contourlab-cli" ballbar
                          "${PREFIX}/share/contourlab/scenarios/ballbar/combined.json" --out "${PREFIX}/bb" --quiet
                  WORKING_DIRECTORY "${PREFIX}/cwd" RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${PREFIX}/bb/ballbar.pdf")
    message(FATAL_ERROR "installed contourlab-cli ballbar wrote no ballbar.pdf (${rc}): ${err}")
  endif()
endif()
if(RUN_GUI)
  execute_process(COMMAND "${PREFIX}/bin/contourlab" --version WORKING_DIRECTORY "${PREFIX}/cwd"
                  OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "^ContourLab ${VERSION}")
    message(FATAL_ERROR "installed contourlab --version: exit ${rc}, '${out}'")
  endif()
  # The last is a double-clicked G-code file: the default scenario with that path.
  foreach(preset default.json papers/seed001_table5_circle_ccc.json examples/gcode_pocket.json examples/pocket.ngc)
    string(MAKE_C_IDENTIFIER "${preset}" tag)
    set(png "${PREFIX}/shot_${tag}.png")
    execute_process(COMMAND "${PREFIX}/bin/contourlab" "${PREFIX}/share/contourlab/scenarios/${preset}"
                            --screenshot "${png}" --size 1024x700
                    WORKING_DIRECTORY "${PREFIX}/cwd" RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 120)
    if(NOT rc EQUAL 0 OR NOT EXISTS "${png}")
      message(FATAL_ERROR "installed contourlab ${preset} --screenshot: exit ${rc}: ${err}")
    endif()
    file(READ "${png}" head LIMIT 24 HEX)
    string(SUBSTRING "${head}" 32 8 w)
    math(EXPR w "0x${w}")
    file(SIZE "${png}" bytes)
    # A real window picture: the size asked for, and far more than a blank image.
    if(w LESS 1024 OR bytes LESS 30000)
      message(FATAL_ERROR "${png}: width ${w}, ${bytes} bytes: not a window picture")
    endif()
  endforeach()
endif()
file(REMOVE_RECURSE "${PREFIX}")
