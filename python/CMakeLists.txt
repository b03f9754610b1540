# eyeplant for Python: the pybind11 module _eyeplant beside the package's __init__.py in build/python/eyeplant,
# so that PYTHONPATH=build/python imports it from the build tree; installed in Debian's dist-packages.
pybind11_add_module(_eyeplant MODULE src/module.cpp src/convert.cpp src/saccade.cpp src/bind_physics.cpp src/bind_planning.cpp src/bind_remote.cpp)
target_link_libraries(_eyeplant PRIVATE eyeplant_warnings)
eyeplant_folder_uses(_eyeplant python wire remote experiments)
set_target_properties(_eyeplant PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/eyeplant)
configure_file(eyeplant/__init__.py ${CMAKE_BINARY_DIR}/python/eyeplant/__init__.py COPYONLY)

set(EYEPLANT_PYTHON_DIR lib/python3/dist-packages/eyeplant CACHE STRING "where the Python package is installed, below the prefix")
install(TARGETS _eyeplant LIBRARY DESTINATION ${EYEPLANT_PYTHON_DIR} COMPONENT python)
install(FILES eyeplant/__init__.py DESTINATION ${EYEPLANT_PYTHON_DIR} COMPONENT python)
