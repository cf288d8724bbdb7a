# The VTK layer in ParaView: the plugin loaded in pvpython on a tiny dam break.
# Tests that do not render run headless (pvpython --dr); the one that renders runs
# on a private Xvfb (Debian's ParaView renders through X only, DEPENDENCIES.md;
# scripts/with_display.sh says why not xvfb-run -a).
set_property(DIRECTORY PROPERTY LABELS pvpython)  # every test here: ctest -L pvpython
set(plugin $<TARGET_FILE:MPSPlugin>)
set(small_dam_break "${PROJECT_SOURCE_DIR}/cases/dam_break_2d/case_small.json")

add_test(NAME pv.simulation_matches_mps_run
  COMMAND ParaView::pvpython --dr ${CMAKE_CURRENT_SOURCE_DIR}/simulation_matches_mps_run.py
          ${plugin} $<TARGET_FILE:mps> ${small_dam_break} ${MPS_TEST_OUTPUT}/pv_simulation_matches_mps_run)
add_test(NAME pv.adaptive_time_step_matches_mps_run
  COMMAND ParaView::pvpython --dr ${CMAKE_CURRENT_SOURCE_DIR}/adaptive_time_step_matches_mps_run.py
          ${plugin} $<TARGET_FILE:mps> ${small_dam_break} ${MPS_TEST_OUTPUT}/pv_adaptive_time_step_matches_mps_run)
add_test(NAME pv.water_height_probe_matches_probes_csv
  COMMAND ParaView::pvpython --dr ${CMAKE_CURRENT_SOURCE_DIR}/water_height_probe_matches_probes_csv.py
          ${plugin} $<TARGET_FILE:mps> ${small_dam_break} ${MPS_TEST_OUTPUT}/pv_water_height_probe_matches_probes_csv)
add_test(NAME pv.earlier_time_reproduces_frame
  COMMAND ParaView::pvpython --dr ${CMAKE_CURRENT_SOURCE_DIR}/earlier_time_reproduces_frame.py
          ${plugin} ${small_dam_break})
add_test(NAME pv.bad_input_gives_empty_output
  COMMAND ParaView::pvpython --dr ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_gives_empty_output.py
          ${plugin} ${small_dam_break})
add_test(NAME pv.model_choices_follow_the_catalogue
  COMMAND ParaView::pvpython --dr ${CMAKE_CURRENT_SOURCE_DIR}/model_choices_follow_the_catalogue.py
          ${plugin} $<TARGET_FILE:mps> ${small_dam_break} ${MPS_TEST_OUTPUT}/pv_model_choices_follow_the_catalogue)
add_test(NAME pv.particle_layers_match_mps_particles
  COMMAND ParaView::pvpython --dr ${CMAKE_CURRENT_SOURCE_DIR}/particle_layers_match_mps_particles.py
          ${plugin} $<TARGET_FILE:mps> ${MPS_TEST_OUTPUT}/pv_particle_layers_match_mps_particles)
add_test(NAME pv.case_script_renders
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/with_display.sh $<TARGET_FILE:ParaView::pvpython> ${CMAKE_CURRENT_SOURCE_DIR}/case_script_renders.py
          ${plugin} ${PROJECT_SOURCE_DIR}/cases/dam_break_2d/probe_in_pipeline.py
          ${MPS_TEST_OUTPUT}/pv_case_script_renders)
find_program(GMSH_EXECUTABLE gmsh REQUIRED)
add_test(NAME pv.ship_deck_pictures
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/with_display.sh $<TARGET_FILE:ParaView::pvpython> ${CMAKE_CURRENT_SOURCE_DIR}/ship_deck_pictures.py
          $<TARGET_FILE:mps> ${GMSH_EXECUTABLE} ${MPS_TEST_OUTPUT}/pv_ship_deck_pictures)
# One thread each: the machine is small and the tests compare bit for bit.
set_tests_properties(pv.simulation_matches_mps_run pv.adaptive_time_step_matches_mps_run pv.earlier_time_reproduces_frame
  pv.water_height_probe_matches_probes_csv
  pv.bad_input_gives_empty_output pv.model_choices_follow_the_catalogue pv.particle_layers_match_mps_particles
  pv.case_script_renders pv.ship_deck_pictures
  PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1" TIMEOUT 300)
