# eyeplant for Python: the pybind11 module _eyeplant beside the package's __init__.py in build/python/eyeplant,
# so that PYTHONPATH=build/python imports it from the build tree; installed in Debian's dist-packages.
pybind11_add_module(_eyeplant MODULE src/module.cpp src/convert.cpp src/saccade.cpp src/bind_physics.cpp src/bind_planning.cpp src/bind_remote.cpp)
target_link_libraries(_eyeplant PRIVATE eyeplant_warnings)
eyeplant_folder_uses(_eyeplant python wire wire_service remote experiments)
set_target_properties(_eyeplant PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/eyeplant)
configure_file(eyeplant/__init__.py ${CMAKE_BINARY_DIR}/python/eyeplant/__init__.py COPYONLY)

set(EYEPLANT_PYTHON_DIR lib/python3/dist-packages/eyeplant CACHE STRING "where the Python package is installed, below the prefix")
# The module finds the shipped DDS configuration from its own folder (src/bind_remote.cpp): the build tree's data
# two folders up, the installed data by the relative path from the package's folder to <prefix>/share/eyeplant, so
# that a --prefix install, the .deb's /usr and a moved prefix all work without an absolute path compiled in.
file(RELATIVE_PATH py_to_installed_data /${EYEPLANT_PYTHON_DIR} /${CMAKE_INSTALL_DATADIR}/eyeplant)
target_compile_definitions(_eyeplant PRIVATE EYEPLANT_PY_TO_BUILD_DATA="../../share/eyeplant"
                                             EYEPLANT_PY_TO_INSTALLED_DATA="${py_to_installed_data}")
install(TARGETS _eyeplant LIBRARY DESTINATION ${EYEPLANT_PYTHON_DIR} COMPONENT python)
install(FILES eyeplant/__init__.py DESTINATION ${EYEPLANT_PYTHON_DIR} COMPONENT python)
