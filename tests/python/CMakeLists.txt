# Python tests that read our output files with real third-party readers (VTK from python3-vtk9).
add_executable(vbox_vtk_sample_writer VtkSampleWriter.cpp)
target_link_libraries(vbox_vtk_sample_writer PRIVATE vboxrt)
add_test(NAME python_vtk_reader
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_vtk_reader.py $<TARGET_FILE:vbox_vtk_sample_writer>)

add_executable(vbox_dat_sample_writer DatSampleWriter.cpp)
target_link_libraries(vbox_dat_sample_writer PRIVATE vboxrt)
add_test(NAME python_vboxplot
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_vboxplot.py
          $<TARGET_FILE:vbox_dat_sample_writer> $<TARGET_FILE:vboxplot>)

# Not a test: runs push.py at a scale into a folder (docs/images/push.png was made with it).
add_executable(vbox_push_scene_run PushSceneRun.cpp)
target_link_libraries(vbox_push_scene_run PRIVATE vboxrt)
