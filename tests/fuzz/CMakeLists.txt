# libFuzzer harnesses (AVT_FUZZ=ON, clang): one per reader of user input. Their seed corpora
# are in corpus/NAME; scripts/fuzz.sh runs them (a short smoke in CI, longer by hand).
set(avt_fuzzers scene_json action_script ui_script checkpoint mesh_import)
foreach(name ${avt_fuzzers})
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_include_directories(${name}_fuzzer PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_options(${name}_fuzzer PRIVATE ${AVT_WARNINGS} -fsanitize=fuzzer)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(scene_json_fuzzer PRIVATE avt_engine)
target_link_libraries(action_script_fuzzer PRIVATE avt_agents)
target_link_libraries(checkpoint_fuzzer PRIVATE avt_agents)
target_link_libraries(mesh_import_fuzzer PRIVATE avt_engine)
# The UI-script reader alone, not the whole studio: its two files and the key names' headers.
find_package(glfw3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
target_sources(ui_script_fuzzer PRIVATE ${CMAKE_SOURCE_DIR}/app/studio/script/ui_script.cpp
  ${CMAKE_SOURCE_DIR}/app/studio/platform/key_names.cpp)
target_link_libraries(ui_script_fuzzer PRIVATE avt_engine glfw PkgConfig::IMGUI)
list(TRANSFORM avt_fuzzers APPEND _fuzzer)
add_custom_target(avt_fuzzers DEPENDS ${avt_fuzzers})
