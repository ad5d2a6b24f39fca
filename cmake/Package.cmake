# Install rules beyond the executables (app/CMakeLists.txt installs those, the
# desktop entry and the icon) and the Debian package (CPack, DEB generator).
#
#   cmake --install build --prefix /usr/local    # or:
#   (cd build && cpack -G DEB)                   # build/indentlab_<version>_<arch>.deb
#
# docs/ is installed with its subfolders (tutorials, reference, engineering).
# The presets are embedded in the executables (cmake/EmbedScenes.cmake), so
# an installed indentlab-batch --preset fig2 needs no file; they are also
# installed as examples of scene files, and the sweep specs of
# resources/sweeps/ beside them (the README's sweep commands use them). Runtime dependencies on shared
# libraries come from the build (dpkg-shlibdeps on the installed binaries);
# what is loaded at run time without being linked (Mesa's DRI drivers for
# EGL, Qt's platform plugins, the font) is listed by hand.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/scenes/ DESTINATION share/indentlab/scenes
        FILES_MATCHING PATTERN "*.json")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/sweeps/ DESTINATION share/indentlab/sweeps
        FILES_MATCHING PATTERN "*.json")
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/CITATION.cff
        ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION share/doc/indentlab)
# The licence also where Debian looks for it (/usr/share/doc/PACKAGE/copyright).
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION share/doc/indentlab RENAME copyright)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION share/doc/indentlab/docs
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png")
# The screenshots and plots the README and docs/ show, at the same relative paths.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/screenshots/
        DESTINATION share/doc/indentlab/resources/screenshots FILES_MATCHING PATTERN "*.png")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/bench/
        DESTINATION share/doc/indentlab/resources/bench FILES_MATCHING PATTERN "*.png")
# The notebooks, beside the documentation that links them.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION share/doc/indentlab/examples
        FILES_MATCHING PATTERN "*.ipynb" PATTERN "*.md")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME indentlab)
set(CPACK_PACKAGE_VENDOR "IndentLab")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "dynamic indentation of an elastic half-space by a rigid punch, live")
set(CPACK_PACKAGE_DESCRIPTION
    "IndentLab solves and shows the dynamic indentation of an elastic half-space by a rigid punch \
(J. Aboudi's 1977 finite-difference scheme and a second-order energy-stable closure): sub-Rayleigh, \
transonic and supersonic contact, smooth or adhesive. indentlab is the Qt6/VTK visualiser, \
indentlab-batch the headless runner (HDF5 output, offscreen frames, films, the paper's figures), \
indentlab-sweep the parameter sweeps.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "IndentLab developers <indentlab@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libgl1-mesa-dri, qt6-qpa-plugins, fonts-dejavu-core")
# The Python module (app/python/, installed in /usr/lib/python3/dist-packages)
# is built for one minor version of the system Python and returns numpy
# arrays and pandas tables.
if(INDENTLAB_BUILD_PYTHON)
  math(EXPR _indentlab_next_minor "${Python_VERSION_MINOR} + 1")
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS
         ", python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}),"
         " python3 (<< ${Python_VERSION_MAJOR}.${_indentlab_next_minor}), python3-numpy, python3-pandas")
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg")
# The notebooks of /usr/share/doc/indentlab/examples.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "jupyter-notebook, python3-matplotlib")
set(CPACK_STRIP_FILES ON)
include(CPack)
