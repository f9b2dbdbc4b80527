# Desktop integration as installed: `cmake --install` into a fresh PREFIX, then the
# .desktop file through desktop-file-validate, the metainfo through appstreamcli
# validate --no-net, the icons of every size, and the MIME types: after
# update-mime-database, GIO names the scenario, capture and G-code files by the types
# the .desktop file opens.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${PREFIX}"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}): ${err}")
endif()
set(share "${PREFIX}/share")
if(NOT EXISTS "${share}/mime/packages/contourlab.xml")
  message(FATAL_ERROR "not installed: share/mime/packages/contourlab.xml")
endif()
if(GUI)
  if(NOT DESKTOP_FILE_VALIDATE OR NOT APPSTREAMCLI)
    message(FATAL_ERROR "desktop-file-validate or appstreamcli missing (desktop-file-utils, appstream)")
  endif()
  set(desktop "${share}/applications/contourlab.desktop")
  execute_process(COMMAND "${DESKTOP_FILE_VALIDATE}" "${desktop}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE out)
  if(NOT rc EQUAL 0 OR NOT out STREQUAL "")
    message(FATAL_ERROR "desktop-file-validate ${desktop}: exit ${rc}\n${out}")
  endif()
  execute_process(COMMAND "${APPSTREAMCLI}" validate --no-net --pedantic "${share}/metainfo/io.github.contourlab.metainfo.xml"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "appstreamcli validate --no-net: exit ${rc}\n${out}")
  endif()
  message(STATUS "appstreamcli: ${out}")
  foreach(n 16 22 24 32 48 64 128 256 512)
    set(png "${share}/icons/hicolor/${n}x${n}/apps/contourlab.png")
    if(NOT EXISTS "${png}")
      message(FATAL_ERROR "not installed: ${png}")
    endif()
    # PNG header: width and height, big-endian, at bytes 16..23.
    file(READ "${png}" head LIMIT 24 HEX)
    string(SUBSTRING "${head}" 32 8 w)
    string(SUBSTRING "${head}" 40 8 h)
    math(EXPR w "0x${w}")
    math(EXPR h "0x${h}")
    if(NOT w EQUAL n OR NOT h EQUAL n)
      message(FATAL_ERROR "${png} is ${w}x${h}, not ${n}x${n}")
    endif()
  endforeach()
  if(NOT EXISTS "${share}/icons/hicolor/scalable/apps/contourlab.svg")
    message(FATAL_ERROR "not installed: the scalable icon")
  endif()
endif()

# MIME: the database of this prefix plus the system's, as a desktop would see it.
find_program(UPDATE_MIME update-mime-database)
find_program(GIO gio)
if(NOT UPDATE_MIME OR NOT GIO)
  message(FATAL_ERROR "update-mime-database or gio missing (shared-mime-info, libglib2.0-bin)")
endif()
block()
  execute_process(COMMAND "${UPDATE_MIME}" "${share}/mime" RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "update-mime-database: ${err}")
  endif()
  set(d "${PREFIX}/mime-check")
  file(MAKE_DIRECTORY "${d}")
  file(COPY_FILE "${SRC}/resources/scenarios/default.json" "${d}/circle.contourlab.json")
  file(COPY_FILE "${SRC}/resources/scenarios/default.json" "${d}/circle.json")
  file(COPY_FILE "${SRC}/resources/captures/circle_capture.json" "${d}/run.capture.json")
  file(COPY_FILE "${SRC}/resources/scenarios/examples/pocket.ngc" "${d}/pocket.ngc")
  file(COPY_FILE "${SRC}/resources/captures/circle_capture.json" "${d}/recorded.json")
  file(COPY_FILE "${SRC}/resources/scenarios/papers/seed001_tables3-4.study.json" "${d}/tables.study.json")
  # By name; then plain .json files by content (the shipped presets are named so), and
  # a study, which is neither, stays JSON.
  set(cases "circle.contourlab.json=application/x-contourlab-scenario"
            "run.capture.json=application/x-contourlab-capture" "pocket.ngc=text/x.gcode"
            "circle.json=application/x-contourlab-scenario" "recorded.json=application/x-contourlab-capture"
            "tables.study.json=application/json")
  foreach(c ${cases})
    string(REPLACE "=" ";" c "${c}")
    list(GET c 0 f)
    list(GET c 1 want)
    execute_process(COMMAND ${CMAKE_COMMAND} -E env "XDG_DATA_DIRS=${share}:/usr/local/share:/usr/share"
                            "XDG_DATA_HOME=${PREFIX}/no-home" ${GIO} info -a standard::content-type "${d}/${f}"
                    OUTPUT_VARIABLE out RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT out MATCHES "standard::content-type: ${want}\n")
      message(FATAL_ERROR "gio: ${f} is not ${want}:\n${out}${err}")
    endif()
  endforeach()
  # Every type the .desktop file opens is known to the database.
  if(GUI)
    file(STRINGS "${share}/applications/contourlab.desktop" line REGEX "^MimeType=")
    string(REGEX REPLACE "^MimeType=" "" line "${line}")
    string(REPLACE "\\" "" line "${line}")  # file(STRINGS) escapes the semicolons
    string(REGEX MATCHALL "[^;]+" line "${line}")
    file(READ "${share}/mime/types" known)
    file(READ "/usr/share/mime/types" sysknown)
    foreach(t ${line})
      if(NOT t STREQUAL "" AND NOT "\n${known}\n${sysknown}" MATCHES "\n${t}\n")
        message(FATAL_ERROR "the .desktop file opens ${t}, which no MIME database defines")
      endif()
    endforeach()
  endif()
endblock()
file(REMOVE_RECURSE "${PREFIX}")
message(STATUS "desktop integration: ok")
