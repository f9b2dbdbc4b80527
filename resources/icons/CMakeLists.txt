# The application icon: contourlab.svg (drawn for the project) installed as the
# scalable hicolor icon, and PNGs of the usual sizes rendered from it at build time
# with Qt SVG (render_icon.cpp), for menus and docks that want bitmaps.
set(CONTOURLAB_ICON_SIZES 16 22 24 32 48 64 128 256 512)
set(svg ${CMAKE_CURRENT_SOURCE_DIR}/contourlab.svg)
install(FILES ${svg} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
if(CONTOURLAB_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Gui Svg)
  add_executable(contourlab-render-icon render_icon.cpp)
  target_link_libraries(contourlab-render-icon PRIVATE Qt6::Gui Qt6::Svg)
  contourlab_warnings(contourlab-render-icon)
  set(out ${PROJECT_BINARY_DIR}/generated/icons)
  set(pngs "")
  foreach(n ${CONTOURLAB_ICON_SIZES})
    list(APPEND pngs ${out}/${n}x${n}/contourlab.png)
  endforeach()
  add_custom_command(OUTPUT ${pngs}
    COMMAND contourlab-render-icon ${svg} ${out} ${CONTOURLAB_ICON_SIZES}
    DEPENDS contourlab-render-icon ${svg}
    COMMENT "icon PNGs ${CONTOURLAB_ICON_SIZES}")
  add_custom_target(contourlab-icons ALL DEPENDS ${pngs})
  foreach(n ${CONTOURLAB_ICON_SIZES})
    install(FILES ${out}/${n}x${n}/contourlab.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${n}x${n}/apps)
  endforeach()
endif()
