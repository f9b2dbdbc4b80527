# MIME types (contourlab.xml); a package's postinst runs update-mime-database through
# dpkg's trigger on /usr/share/mime/packages, so nothing else is needed here.
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/contourlab.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
