# tests/frontends: camera, materials, scene drawing and `facet render`, in-process, plus
# ctest runs of the real `facet` binary for its exit codes.
facet_add_gtest(test_frontends unit
  SOURCES test_camera.cpp test_materials.cpp test_scene_draw.cpp test_render_command.cpp test_framebuffer_image.cpp
    test_info_convert.cpp
    test_scene_textures.cpp test_warning_summary.cpp test_frame.cpp
    test_feature_edges.cpp test_render_display.cpp test_render_stereo.cpp test_render_cuts.cpp
    test_problem_overlay.cpp
  LIBS facet_test_cli)
# --fog*, --camera-azimuth/elevation/orthographic, --grid, --walk, --turntable.
facet_add_gtest(test_camfog unit
  SOURCES test_camera_turn.cpp test_fog_settings.cpp test_floor_grid.cpp test_render_camfog.cpp
  LIBS facet_cli GIF::GIF)
facet_add_corpus_gtest(test_frontends_corpus
  SOURCES test_materials_corpus.cpp test_render_corpus.cpp
  LIBS facet_cli)
# `facet view` without a display: its camera controller (frontends/viewer/view_controller.h)
# and its command line (frontends/cli/view_command.h).
facet_add_gtest(test_view_controller unit
  SOURCES test_view_controller.cpp test_view_command.cpp
  LIBS facet_cli)
# The keys of `facet view` (frontends/viewer/view_keys.h), its walkthrough motion
# (frontends/viewer/walk_motion.h) and the `facet render` command line it prints
# (frontends/cli/render_arguments.h).
facet_add_gtest(test_view_keys unit
  SOURCES test_view_keys.cpp test_walk_motion.cpp test_render_arguments.cpp
  LIBS facet_ui facet_test_cli)
# Several models in one picture: the sheet's layout, captions and `facet render a b c`.
facet_add_gtest(test_tiling unit
  SOURCES test_tiling.cpp test_render_tiling.cpp
  LIBS facet_test_cli)
# The user interface drawn by the rasteriser (frontends/viewer/ui_draw.h).
facet_add_gtest(test_ui_draw unit
  SOURCES test_ui_draw.cpp
  LIBS facet_test_ui)
# VRML Material transparency: the sorted, blended pass of frontends/viewer/transparency.h.
facet_add_gtest(test_transparency unit
  SOURCES test_transparency.cpp
  LIBS facet_cli)
# `facet convert` keeps the look (tests/frontends/convert_look.h).
facet_add_gtest(test_convert_look unit
  SOURCES test_convert_look.cpp
  LIBS facet_cli)
facet_add_corpus_gtest(test_convert_corpus
  SOURCES test_convert_corpus.cpp
  LIBS facet_cli)

# The checked-in sample is what tools/make_sample.cpp generates (run `ninja sample` if not).
add_test(NAME sample_bracket_is_generated
  COMMAND facet_make_sample --check ${PROJECT_SOURCE_DIR}/samples/bracket.stl)
set_tests_properties(sample_bracket_is_generated PROPERTIES LABELS unit)

# facet_exit_test(NAME CODE REGEX ARGS...): `facet ARGS...` exits with CODE and its output
# (stdout and stderr) matches REGEX.
set(FACET_CLI_SCRATCH "${CMAKE_BINARY_DIR}/test-output/frontends_cli")
file(MAKE_DIRECTORY "${FACET_CLI_SCRATCH}")
function(facet_exit_test name code regex)
  set(command "\"$<TARGET_FILE:facet>\"")
  foreach(arg IN LISTS ARGN)
    string(APPEND command " '${arg}'")
  endforeach()
  add_test(NAME facet_cli_${name}
    COMMAND sh -c "${command} 2>&1; rc=$?; if test $rc -eq ${code}; then echo EXIT-AS-EXPECTED; else echo EXIT-WRONG $rc; fi")
  # PASS_REGULAR_EXPRESSION replaces the exit-code check, so the script reports it.
  set_tests_properties(facet_cli_${name} PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "${regex}"
    FAIL_REGULAR_EXPRESSION "EXIT-WRONG")
endfunction()

set(sample "${PROJECT_SOURCE_DIR}/samples/bracket.stl")

# `facet` links no window library (its start-up stays small: frontends/cli/main.cpp), and
# `facet view` without facet-view beside it says which file it could not start.
if(TARGET facet-view)
  add_test(NAME facet_cli_links_no_sdl
    COMMAND sh -c "readelf -d \"$<TARGET_FILE:facet>\" | grep NEEDED; if readelf -d \"$<TARGET_FILE:facet>\" | grep -q 'NEEDED.*SDL'; then echo LINKS-SDL; fi")
  set_tests_properties(facet_cli_links_no_sdl PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "libc[.]so" FAIL_REGULAR_EXPRESSION "LINKS-SDL")
  add_test(NAME facet_cli_view_without_window
    COMMAND sh -c "mkdir -p '${FACET_CLI_SCRATCH}/alone' && cp \"$<TARGET_FILE:facet>\" '${FACET_CLI_SCRATCH}/alone/facet' && '${FACET_CLI_SCRATCH}/alone/facet' view '${PROJECT_SOURCE_DIR}/samples/bracket.stl' 2>&1; echo exit=$?")
  set_tests_properties(facet_cli_view_without_window PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "facet view: cannot start [^\n]*alone/facet-view: No such file or directory\nexit=1")
endif()
facet_exit_test(help 0 "--resolution" render --help)
facet_exit_test(version 0 "facet ${PROJECT_VERSION}\nbuilt with [^\n]*-march=${FACET_ARCH} \\(vector code: [^)]+\\)" --version)
facet_exit_test(no_subcommand 2 "subcommand")
facet_exit_test(no_model 2 "model" render)
facet_exit_test(zero_resolution 2 "--resolution" render ${sample} -o ${FACET_CLI_SCRATCH}/x.png --resolution 0,10)
facet_exit_test(negative_threads 2 "--threads" render ${sample} -o ${FACET_CLI_SCRATCH}/x.png --threads -2)
facet_exit_test(unknown_material 2 "plutonium" render ${sample} -o ${FACET_CLI_SCRATCH}/x.png --material plutonium)
facet_exit_test(unknown_option 2 "--frobnicate" render ${sample} -o ${FACET_CLI_SCRATCH}/x.png --frobnicate)
facet_exit_test(missing_file 1 "${FACET_CLI_SCRATCH}/missing.stl" render ${FACET_CLI_SCRATCH}/missing.stl -o ${FACET_CLI_SCRATCH}/x.png)
facet_exit_test(unknown_format 1 "unknown model format" render ${PROJECT_SOURCE_DIR}/CMakeLists.txt -o ${FACET_CLI_SCRATCH}/x.png)
set(tiny_vrml "${PROJECT_SOURCE_DIR}/tests/data/vrml/info_tiny_v2.wrl")
facet_exit_test(view_help 0 "--mouse" view --help)
facet_exit_test(view_bad_mouse 2 "--mouse" view ${sample} --mouse sideways)
facet_exit_test(view_zero_resolution 2 "--resolution" view ${sample} --resolution 0,10)
facet_exit_test(view_render_only_output 2 "-o" view ${sample} -o ${FACET_CLI_SCRATCH}/x.png)
facet_exit_test(view_exit_without_screenshot 2 "--exit-after-screenshot" view ${sample} --exit-after-screenshot)
facet_exit_test(info_help 0 "--json" info --help)
facet_exit_test(info_tiny 0 "triangles:   4 drawn, 2 unique" info ${tiny_vrml})
facet_exit_test(info_missing 1 "${FACET_CLI_SCRATCH}/missing.wrl" info ${tiny_vrml} ${FACET_CLI_SCRATCH}/missing.wrl)
facet_exit_test(convert_help 0 "--format" convert --help)
facet_exit_test(convert_bad_format 2 "--format" convert ${tiny_vrml} ${FACET_CLI_SCRATCH}/x.stl --format obj)
facet_exit_test(convert_unwritable 1 "${FACET_CLI_SCRATCH}/no_dir/x.stl" convert ${tiny_vrml} ${FACET_CLI_SCRATCH}/no_dir/x.stl)
facet_exit_test(convert_to_stl_no_color 0 "wrote ${FACET_CLI_SCRATCH}/tiny_nc.stl \\(stl-binary, 4 triangles\\)" convert ${tiny_vrml} ${FACET_CLI_SCRATCH}/tiny_nc.stl --no-color)
facet_exit_test(convert_to_stl 0 "wrote ${FACET_CLI_SCRATCH}/tiny.stl \\(stl-binary, 4 triangles\\)" convert ${tiny_vrml} ${FACET_CLI_SCRATCH}/tiny.stl)
facet_exit_test(render_vrml_bad_viewpoint 2 "no such viewpoint" render ${tiny_vrml} -o ${FACET_CLI_SCRATCH}/v.png --resolution 8,6 --viewpoint 7)
facet_exit_test(tile_too_few_cells 2 "--tile: 1x1 has 1 cells for 2 models" render ${sample} ${sample} -o ${FACET_CLI_SCRATCH}/sheet.png --tile 1x1)
facet_exit_test(tile_failing_model 1 "wrote ${FACET_CLI_SCRATCH}/sheet.png \\(40x20, 2 models in 2x1 cells, 1 failed\\)" render ${sample} ${FACET_CLI_SCRATCH}/missing.stl -o ${FACET_CLI_SCRATCH}/sheet.png --resolution 40,20)
set(repeated_vrml "${PROJECT_SOURCE_DIR}/tests/data/vrml/warnings_repeated_v1.wrl")
facet_exit_test(render_warnings_grouped 0 "reflSpecular' of Material ignored \\(3 times, first at line 5\\)" render ${repeated_vrml} -o ${FACET_CLI_SCRATCH}/w.png --resolution 8,6)
facet_exit_test(render_verbose 0 "warnings_repeated_v1.wrl:11:33: warning: unknown field 'reflSpecular'" render ${repeated_vrml} -o ${FACET_CLI_SCRATCH}/w.png --resolution 8,6 --verbose)
facet_exit_test(info_verbose_help 0 "--verbose" info --help)
facet_exit_test(info_verbose_with_value 2 "verbose" info --verbose=often ${repeated_vrml})
facet_exit_test(convert_verbose_help 0 "--verbose" convert --help)
facet_exit_test(render_bad_mode 2 "--mode: hidden not in" render ${sample} -o ${FACET_CLI_SCRATCH}/x.png --mode hidden)
facet_exit_test(render_bad_line_width 2 "--line-width" render ${sample} -o ${FACET_CLI_SCRATCH}/x.png --mode wireframe --line-width 0)
facet_exit_test(render_bad_feature_angle 2 "--feature-angle" render ${sample} -o ${FACET_CLI_SCRATCH}/x.png -e --feature-angle 0)
facet_exit_test(render_sample 0 "wrote ${FACET_CLI_SCRATCH}/sample.png \\(80x60\\)" render ${sample} -o ${FACET_CLI_SCRATCH}/sample.png --resolution 80,60 --up +Z --view iso)
# Cut sections (frontends/cli/cut_options.h).
facet_exit_test(cut_too_many 2 "--cut: at most 6" render ${sample} -o ${FACET_CLI_SCRATCH}/x.png --cut xy --cut xy --cut xy --cut xy --cut xy --cut xy --cut xy)
facet_exit_test(cut_zero_normal 2 "--cut: '0,0,0,1'" render ${sample} -o ${FACET_CLI_SCRATCH}/x.png --cut 0,0,0,1)
facet_exit_test(cut_bad_name 2 "--cut: 'xx'" render ${sample} -o ${FACET_CLI_SCRATCH}/x.png --cut xx)
facet_exit_test(cut_cap_without_cut 2 "--cut-cap: needs a --cut" render ${sample} -o ${FACET_CLI_SCRATCH}/x.png --cut-cap)

# The viewer's draw calls on the sample model, facet against Mesa (OSMesa llvmpipe).
if(FACET_MESA AND NOT FACET_FUZZ)
  facet_add_gtest(test_frontends_mesa conformance
    SOURCES test_frontends_mesa.cpp
    LIBS facet_test_cli facet_osmesa_reference)
  # VRML transparency's sorted, blended pass against Mesa given the same draws.
  facet_add_gtest(test_transparency_mesa conformance
    SOURCES test_transparency_mesa.cpp
    LIBS facet_viewer facet_osmesa_reference)
endif()

# --texture on any model: the mapping formulas and resources, the options, the goldens
# (frontends/viewer/texture_mapping.h, frontends/cli/texture_options.h).
facet_add_gtest(test_frontends_texture unit
  SOURCES test_texture_mapping.cpp test_render_texture.cpp
  LIBS facet_test_cli)
target_include_directories(test_frontends_texture PRIVATE ${STB_INCLUDE_DIR})
facet_exit_test(render_texture_missing 1 "${FACET_CLI_SCRATCH}/missing_texture.png" render ${sample} -o ${FACET_CLI_SCRATCH}/t.png --resolution 8,6 --texture ${FACET_CLI_SCRATCH}/missing_texture.png)
facet_exit_test(render_texture_bad_mapping 2 "--texture-mapping" render ${sample} -o ${FACET_CLI_SCRATCH}/t.png --texture ${PROJECT_SOURCE_DIR}/tests/data/images/wood.png --texture-mapping cube)
facet_exit_test(render_texture_wood 0 "wrote ${FACET_CLI_SCRATCH}/wood.png \\(80x60\\)" render ${sample} -o ${FACET_CLI_SCRATCH}/wood.png --resolution 80,60 --up +Z --view iso --texture ${PROJECT_SOURCE_DIR}/tests/data/images/wood.png)
# The window's menu bar and what its items change (frontends/viewer/view_menus.h), headless.
facet_add_gtest(test_view_menus unit
  SOURCES test_view_menus.cpp
  LIBS facet_ui facet_test_cli)
# Measuring in `facet view`: snapping to vertices on screen, distances, the overlay
# (frontends/viewer/measure.h, measure_overlay.h).
facet_add_gtest(test_measure unit
  SOURCES test_measure.cpp
  LIBS facet_viewer)
# A smooth `facet view`: the coarse mesh drawn while moving, the detail of each frame, the
# loading progress bar (frontends/viewer/coarse_mesh.h, frame_detail.h, load_progress.h).
facet_add_gtest(test_view_smooth unit
  SOURCES test_view_smooth.cpp
  LIBS facet_viewer)
# `facet check` (frontends/cli/check_command.h): reports, exit codes, --fix.
facet_add_gtest(test_check_command unit
  SOURCES test_check_command.cpp
  LIBS facet_test_cli)
facet_exit_test(check_help 0 "--normal-angle" check --help)
facet_exit_test(check_sample 0 "result: every rule holds" check ${sample})
facet_exit_test(check_sample_strict 3 "positive-octant     BROKEN" check ${sample} --strict)
facet_exit_test(check_missing 1 "${FACET_CLI_SCRATCH}/missing.stl" check ${FACET_CLI_SCRATCH}/missing.stl)
facet_exit_test(check_bad_normal_angle 2 "--normal-angle" check ${sample} --normal-angle 200)
facet_exit_test(check_bad_tolerance 2 "--tolerance" check ${sample} --tolerance -1)
facet_exit_test(check_fix_two_models 2 "--fix" check ${sample} ${sample} --fix ${FACET_CLI_SCRATCH}/fixed.stl)
facet_exit_test(check_fix_sample 0 "wrote ${FACET_CLI_SCRATCH}/fixed.stl \\(25024 facets\\)" check ${sample} --fix ${FACET_CLI_SCRATCH}/fixed.stl)
