# Fuzz targets of hvi's text input formats. The replay build (any compiler)
# runs the kept corpus as a CTest test; -DHVI_FUZZ=ON (clang) adds libFuzzer
# binaries for new fuzzing sessions, whose interesting inputs go back into
# tests/fuzz/corpus/.
find_package(CLI11 REQUIRED)
add_executable(whipple_scene_replay replay_main.cpp whipple_scene_fuzz.cpp)
target_include_directories(whipple_scene_replay PRIVATE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(whipple_scene_replay PRIVATE hvi_dev CLI11::CLI11)
add_test(NAME whipple_scene_corpus
         COMMAND whipple_scene_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/whipple_scene)
if(HVI_FUZZ)
  add_executable(whipple_scene_fuzz whipple_scene_fuzz.cpp)
  target_include_directories(whipple_scene_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  target_link_libraries(whipple_scene_fuzz PRIVATE hvi_dev CLI11::CLI11)
  target_compile_options(whipple_scene_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
  target_link_options(whipple_scene_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
