# The Debian package, built by CPack from the install rules (scripts/package.sh runs it). Its
# dependencies are computed from the binaries by dpkg-shlibdeps; the Qt plugins QNav loads (the
# xcb and offscreen platforms) are named below.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME qnav)
set(CPACK_PACKAGE_VENDOR "The QNav authors")
set(CPACK_PACKAGE_CONTACT "${QNAV_MAINTAINER}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "reinforcement learning robot navigation lab")
# Lines of at most 72 characters (lintian: extended-description-line-too-long).
set(CPACK_PACKAGE_DESCRIPTION
    "QNav is a desktop lab for teaching and exploring reinforcement
learning in robot navigation. It reimplements the paper 'A
Reinforcement Learning Based Robotic Navigation System': an AmigoBot
with sonar learns by tabular Q-learning, with no map, to drive out of a
spiral maze. The window shows the robot, its sonar, the Q-table, the
reward tables and the paper's figures live; qnav-cli runs the same
experiments without a window, byte for byte reproducible from a seed.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # qnav_VERSION-RELEASE_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_RELEASE ${QNAV_PACKAGE_RELEASE})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${QNAV_HOMEPAGE_URL}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Plugins, which dpkg-shlibdeps cannot see: the xcb and offscreen platforms (the window, and
# --screenshot without a display). The SVG icon engine comes with libqt6svg6, which QNav links.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
# Qt's own texts (standard buttons, file dialogs) in the user's language; QNav's own catalogues
# are built into the program.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_THREADS 2)
include(CPack)
