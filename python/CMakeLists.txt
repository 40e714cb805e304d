# The `sandwall` Python package: the compiled module _sandwall beside the package's
# pure-Python files, assembled in <build>/python/sandwall so that
#   PYTHONPATH=<build>/python python3 -c "import sandwall"
# works from the build tree; `cmake --install` puts the package in
# SANDWALL_PYTHON_INSTALL_DIR (Debian's dist-packages by default).
# NO_EXTRAS: no link-time optimisation (minutes of serial linking for nothing the
# module needs: the core is already optimised).
pybind11_add_module(_sandwall MODULE NO_EXTRAS
  src/module.cpp src/errors.cpp src/world.cpp src/servo.cpp src/lab_tests.cpp src/own_test.cpp)
target_link_libraries(_sandwall PRIVATE sandwall_core)
set(package_dir ${CMAKE_BINARY_DIR}/python/sandwall)
set_target_properties(_sandwall PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The package's Python files, its type stubs and the marker that it is typed (PEP 561).
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sandwall/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/sandwall/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/sandwall/py.typed)
set(package_copies)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${package_dir}/${name}
    DEPENDS ${source})
  list(APPEND package_copies ${package_dir}/${name})
endforeach()
add_custom_target(sandwall_python_package ALL DEPENDS ${package_copies})
add_dependencies(_sandwall sandwall_python_package)

set(SANDWALL_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the sandwall Python package, relative to the prefix")
install(TARGETS _sandwall LIBRARY DESTINATION ${SANDWALL_PYTHON_INSTALL_DIR}/sandwall)
install(FILES ${package_sources} DESTINATION ${SANDWALL_PYTHON_INSTALL_DIR}/sandwall)

if(SANDWALL_TESTS)
  # pytest from Debian, on the package in the build tree, with the command-line
  # executable beside it (the tests compare the two).
  add_test(NAME python
    COMMAND ${Python_EXECUTABLE} -m pytest -q ${CMAKE_CURRENT_SOURCE_DIR}/tests -p no:cacheprovider)
  set_tests_properties(python PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SANDWALL_BINARY=$<TARGET_FILE:sandwall>;SANDWALL_SOURCE_DIR=${CMAKE_SOURCE_DIR};OMP_WAIT_POLICY=passive")
endif()
