# What an installed QNav needs beside its programs (top-level CMakeLists.txt installs those): the
# bundled mazes in share/qnav/mazes (core/config/BundledMazes.cpp finds them there beside the
# program), the menu entry and its icons (the SVG, and PNG sizes rendered here with Debian's
# rsvg-convert), the AppStream metadata, man pages written by Debian's help2man from each
# program's --help, and the copyright and changelog a Debian package carries. The scenarios are
# code in core/config, not files. Paths are relative to the install prefix; bin/ and share/ are
# fixed because the programs look for ../share/qnav beside themselves.

set(share_qnav share/qnav)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/mazes/ DESTINATION ${share_qnav}/mazes
        FILES_MATCHING PATTERN "*.json")

# Menu entry and AppStream metadata.
install(FILES ${QNAV_APP_ID}.desktop DESTINATION share/applications)
configure_file(${QNAV_APP_ID}.metainfo.xml.in ${CMAKE_CURRENT_BINARY_DIR}/${QNAV_APP_ID}.metainfo.xml
               @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${QNAV_APP_ID}.metainfo.xml DESTINATION share/metainfo)

# Icons: the scalable one as it is, PNGs rendered at build time.
install(FILES qnav.svg DESTINATION share/icons/hicolor/scalable/apps RENAME ${QNAV_APP_ID}.svg)
find_program(QNAV_RSVG_CONVERT rsvg-convert)
if(QNAV_RSVG_CONVERT)
  set(icon_files)
  foreach(size 16 24 32 48 64 128 256)
    set(png ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}/${QNAV_APP_ID}.png)
    add_custom_command(OUTPUT ${png}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}
      COMMAND ${QNAV_RSVG_CONVERT} --width ${size} --height ${size} --output ${png}
              ${CMAKE_CURRENT_SOURCE_DIR}/qnav.svg
      DEPENDS qnav.svg
      COMMENT "Rendering the ${size} px icon" VERBATIM)
    list(APPEND icon_files ${png})
    install(FILES ${png} DESTINATION share/icons/hicolor/${size}x${size}/apps)
  endforeach()
  add_custom_target(qnav_icons ALL DEPENDS ${icon_files})
else()
  message(WARNING "rsvg-convert (Debian: librsvg2-bin) not found: only the SVG icon is installed")
endif()

# Man pages from --help and --version, compressed as Debian wants them.
find_program(QNAV_HELP2MAN help2man)
find_program(QNAV_GZIP gzip)
if(QNAV_HELP2MAN AND QNAV_GZIP AND TARGET qnav)
  set(man_files)
  foreach(program qnav qnav-cli)
    if(program STREQUAL "qnav")
      set(summary "watch a robot learn by Q-learning to drive out of a maze")
    else()
      set(summary "run QNav's Q-learning navigation experiments without a window")
    endif()
    set(page ${CMAKE_CURRENT_BINARY_DIR}/man/${program}.1)
    add_custom_command(OUTPUT ${page}.gz
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/man
      # The GUI's --help needs no screen.
      COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
              ${QNAV_HELP2MAN} --no-info --no-discard-stderr --section=1 --name=${summary}
              --include=${CMAKE_CURRENT_SOURCE_DIR}/man/${program}.h2m --output=${page}
              $<TARGET_FILE:${program}>
      COMMAND ${QNAV_GZIP} -9 -n -f ${page}
      DEPENDS ${program} man/${program}.h2m
      COMMENT "Writing the man page of ${program} with help2man" VERBATIM)
    list(APPEND man_files ${page}.gz)
    install(FILES ${page}.gz DESTINATION share/man/man1)
  endforeach()
  add_custom_target(qnav_man_pages ALL DEPENDS ${man_files})
else()
  message(WARNING "help2man or gzip not found (or no GUI build): no man pages")
endif()

# The copyright and changelog of the Debian package (in share/doc/qnav for any install).
configure_file(packaging/copyright.in ${CMAKE_CURRENT_BINARY_DIR}/doc/copyright @ONLY)
configure_file(packaging/changelog.Debian.in ${CMAKE_CURRENT_BINARY_DIR}/doc/changelog.Debian
               @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/doc/copyright DESTINATION share/doc/qnav)
if(QNAV_GZIP)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/doc/changelog.Debian.gz
    COMMAND ${QNAV_GZIP} -9 -n -k -f ${CMAKE_CURRENT_BINARY_DIR}/doc/changelog.Debian
    DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/doc/changelog.Debian VERBATIM)
  add_custom_target(qnav_changelog ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/doc/changelog.Debian.gz)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/doc/changelog.Debian.gz DESTINATION share/doc/qnav)
endif()
