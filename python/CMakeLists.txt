# the Python module `aeroform`: the package in python/aeroform and its native half _aeroform
# (pybind11). In the build tree: PYTHONPATH=<build>/python; installed: AEROFORM_PYTHON_INSTALL_DIR.
pybind11_add_module(_aeroform MODULE src/module.cc)
target_link_libraries(_aeroform PRIVATE aeroform_run aeroform_flags)  # the run library, never the program's
set(package_dir ${CMAKE_BINARY_DIR}/python/aeroform)
set_target_properties(_aeroform PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
set(package_files __init__.py _errors.py _aeroform.pyi py.typed)
foreach(file IN LISTS package_files)
  configure_file(aeroform/${file} ${package_dir}/${file} COPYONLY)
endforeach()
list(TRANSFORM package_files PREPEND aeroform/)

set(AEROFORM_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the Python package, relative to the prefix (Debian's layout)")
install(TARGETS _aeroform LIBRARY DESTINATION ${AEROFORM_PYTHON_INSTALL_DIR}/aeroform COMPONENT runtime)
install(FILES ${package_files} DESTINATION ${AEROFORM_PYTHON_INSTALL_DIR}/aeroform COMPONENT runtime)
