# The Python package gelnet (docs/python.md): the extension _gelnet (pybind11)
# over the same libraries as the CLI, and the pure-Python part gelnet/*.py,
# both put into ${PROJECT_BINARY_DIR}/python/gelnet/ so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import gelnet"
# works after scripts/setup.sh, and installed by `cmake --install` into
# GELNET_PYTHON_INSTALL_DIR under the prefix.
set(GELNET_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/gelnet)
set(GELNET_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING
    "Where cmake --install puts the package gelnet, relative to the prefix")

# NO_EXTRAS: no link-time optimisation (the libraries are not compiled for
# it) and no stripping.
pybind11_add_module(_gelnet MODULE NO_EXTRAS
  module.cc
  arrays.cc
  options.cc
  bind_network.cc
  bind_relax.cc
  bind_analysis.cc
  bind_io.cc
  bind_experiment.cc)
target_link_libraries(_gelnet PRIVATE gelnet_experiment)
set_target_properties(_gelnet PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${GELNET_PYTHON_DIR})

# The pure-Python modules, copied at build time (edits reach build/python on
# the next build).
set(GELNET_PYTHON_FILES __init__.py _options.py _results.py _run.py)
set(copied "")
foreach(file ${GELNET_PYTHON_FILES})
  add_custom_command(
    OUTPUT ${GELNET_PYTHON_DIR}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different
            ${CMAKE_CURRENT_SOURCE_DIR}/gelnet/${file} ${GELNET_PYTHON_DIR}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gelnet/${file}
    COMMENT "gelnet/${file}")
  list(APPEND copied ${GELNET_PYTHON_DIR}/${file})
endforeach()
add_custom_target(gelnet_python_files ALL DEPENDS ${copied})
add_dependencies(_gelnet gelnet_python_files)
# `cmake --build build --target python` builds the package alone.
add_custom_target(python DEPENDS _gelnet gelnet_python_files)

install(TARGETS _gelnet LIBRARY DESTINATION ${GELNET_PYTHON_INSTALL_DIR}/gelnet)
list(TRANSFORM GELNET_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/gelnet/)
install(FILES ${GELNET_PYTHON_FILES}
        DESTINATION ${GELNET_PYTHON_INSTALL_DIR}/gelnet)
