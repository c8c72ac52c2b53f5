# The `avt` Python package (pybind11 and numpy from Debian): build/python/avt holds the
# compiled core _avt and the pure-Python layer, importable with PYTHONPATH=build/python;
# `cmake --install` puts it into the interpreter's site-packages (AVT_PYTHON_INSTALL_DIR).
# The interpreter and pybind11 are found in the top-level CMakeLists.txt (the tests use it too).

set(AVT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/avt)
# NO_EXTRAS: no link-time optimisation (its serial LTRANS step only slows the build down).
pybind11_add_module(_avt MODULE NO_EXTRAS avt_module.cpp agent_bindings.cpp)
target_compile_options(_avt PRIVATE ${AVT_WARNINGS})
target_include_directories(_avt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(_avt PRIVATE AVT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(_avt PRIVATE avt_eval)

set_target_properties(_avt PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${AVT_PYTHON_DIR})
# Copied at build time, so an edit of a .py file shows up after `cmake --build`.
set(avt_python_sources ${CMAKE_CURRENT_SOURCE_DIR}/avt/__init__.py ${CMAKE_CURRENT_SOURCE_DIR}/avt/spaces.py)
# The paper's protocol scene ships in the package: avt.make() and gymnasium.make("AVT-v0")
# use it when given no scene (its target models come from the asset library, engine/io/target_library.h).
set(avt_protocol_scene ${CMAKE_SOURCE_DIR}/scenes/experiments/base.json)
add_custom_command(TARGET _avt POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${avt_python_sources} ${AVT_PYTHON_DIR}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${AVT_PYTHON_DIR}/scenes
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${avt_protocol_scene} ${AVT_PYTHON_DIR}/scenes/paper_protocol.json
  COMMENT "avt Python package -> ${AVT_PYTHON_DIR}")

set(AVT_PYTHON_INSTALL_DIR ${Python3_SITEARCH} CACHE PATH "Where cmake --install puts the avt package")
# The DQN's LibTorch module goes beside _avt, where the module loader looks (engine/io/lazy_module.h).
install(TARGETS _avt avt_torch LIBRARY DESTINATION ${AVT_PYTHON_INSTALL_DIR}/avt)
install(FILES ${avt_python_sources} DESTINATION ${AVT_PYTHON_INSTALL_DIR}/avt)
install(FILES ${avt_protocol_scene} DESTINATION ${AVT_PYTHON_INSTALL_DIR}/avt/scenes RENAME paper_protocol.json)
