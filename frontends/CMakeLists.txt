# frontends/: the CLI, the SDL window and the viewer logic both share.

# facet_viewer: loading, view settings, camera, materials, scene -> draw calls, one frame,
# warning summaries. No CLI11, no SDL: shared by `facet` and the window.
add_library(facet_viewer
  viewer/camera.cpp
  viewer/display_draw.cpp
  viewer/display_geometry.cpp
  viewer/feature_edges.cpp
  viewer/floor_grid.cpp
  viewer/fog_settings.cpp
  viewer/cut_sections.cpp
  viewer/caption.cpp
  viewer/coarse_mesh.cpp
  viewer/frame.cpp
  viewer/framebuffer_image.cpp
  viewer/load_model.cpp
  viewer/load_progress.cpp
  viewer/luma_colors.cpp
  viewer/materials.cpp
  viewer/recent_files.cpp
  viewer/measure.cpp
  viewer/measure_overlay.cpp
  viewer/model_texture.cpp
  viewer/problem_overlay.cpp
  viewer/scene_draw.cpp
  viewer/scene_textures.cpp
  viewer/texture_mapping.cpp
  viewer/stereo.cpp
  viewer/turntable.cpp
  viewer/sheet.cpp
  viewer/tiling.cpp
  viewer/transparency.cpp
  viewer/view_controller.cpp
  viewer/view_settings.cpp
  viewer/walk.cpp
  viewer/walk_motion.cpp
  viewer/warning_summary.cpp
)
target_include_directories(facet_viewer PUBLIC ${PROJECT_SOURCE_DIR} ${GLM_INCLUDE_DIR})
# stb_easy_font (libstb-dev) for the captions of frontends/viewer/caption.cpp.
target_include_directories(facet_viewer SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(facet_viewer PUBLIC facet_raster facet_formats facet_options)
# meshoptimizer (libmeshoptimizer-dev): the simplified mesh `facet view` draws while the camera
# moves (frontends/viewer/coarse_mesh.cpp).
find_package(meshoptimizer CONFIG REQUIRED)
target_link_libraries(facet_viewer PRIVATE meshoptimizer::meshoptimizer)

# facet_ui: Dear ImGui's draw lists through the rasteriser and the menus of the window (no SDL).
add_library(facet_ui viewer/ui_draw.cpp viewer/view_keys.cpp viewer/view_menus.cpp)
target_include_directories(facet_ui PUBLIC ${PROJECT_SOURCE_DIR} ${GLM_INCLUDE_DIR})
target_include_directories(facet_ui SYSTEM PUBLIC ${IMGUI_INCLUDE_DIR})
target_link_libraries(facet_ui PUBLIC facet_viewer facet_raster facet_options ${IMGUI_LIBRARY})

# facet_cli: the subcommands, as a library so that tests run them in-process.
add_library(facet_cli cli/progress.cpp cli/render_command.cpp cli/render_sheet.cpp cli/info_command.cpp cli/convert_command.cpp cli/check_command.cpp cli/json_text.cpp cli/cli.cpp cli/view_command.cpp
  cli/option_checks.cpp cli/camera_options.cpp cli/cut_options.cpp cli/display_options.cpp cli/fog_options.cpp
  cli/grid_options.cpp cli/render_arguments.cpp cli/stereo_options.cpp cli/texture_options.cpp cli/tiling_options.cpp cli/turntable_options.cpp
  cli/version.cpp)
target_include_directories(facet_cli PUBLIC ${PROJECT_SOURCE_DIR} ${CLI11_INCLUDE_DIR})
target_link_libraries(facet_cli PUBLIC facet_viewer)

# facet_window: `facet view`, the interactive window (frontends/window/, the only SDL user),
# built when SDL2 (libsdl2-dev) is found, in its own executable facet-view, which `facet view`
# starts (frontends/cli/main.cpp: `facet` itself links no SDL, so a render does not load it).
find_package(SDL2 CONFIG QUIET)
# What `facet --version` says of this build (frontends/cli/version.h).
if(FACET_MESA)
  set(facet_build_mesa 1)
else()
  set(facet_build_mesa 0)
endif()
if(SDL2_FOUND)
  set(facet_build_window 1)
else()
  set(facet_build_window 0)
endif()
set_source_files_properties(cli/version.cpp PROPERTIES COMPILE_DEFINITIONS
  "FACET_VERSION=\"${PROJECT_VERSION}\";FACET_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\";FACET_BUILD_ARCH=\"${FACET_ARCH}\";FACET_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";FACET_BUILD_MESA=${facet_build_mesa};FACET_BUILD_WINDOW=${facet_build_window}")
add_executable(facet cli/main.cpp)
target_link_libraries(facet PRIVATE facet_cli facet_raster facet_formats)
if(SDL2_FOUND)
  add_library(facet_window window/view_session.cpp window/view_window.cpp window/window_ui.cpp
    window/window_surface.cpp window/view_measure.cpp window/view_script.cpp
    window/view_script_player.cpp window/frame_worker.cpp window/model_loader.cpp
    window/frame_stats.cpp)
  target_link_libraries(facet_window PUBLIC facet_cli facet_ui SDL2::SDL2)
  add_executable(facet-view window/main.cpp)
  target_link_libraries(facet-view PRIVATE facet_window facet_cli facet_raster facet_formats)
  target_compile_definitions(facet PRIVATE FACET_HAVE_WINDOW)
  # Building facet builds the window it starts (tests and scripts name only facet).
  add_dependencies(facet facet-view)
else()
  message(STATUS "SDL2 not found: facet view is not built")
endif()

# The project's sample model, generated (tools/make_sample.cpp) and checked in:
#   ninja sample   rewrites samples/bracket.stl
add_executable(facet_make_sample ${PROJECT_SOURCE_DIR}/tools/make_sample.cpp)
target_include_directories(facet_make_sample PRIVATE ${GLM_INCLUDE_DIR})
target_link_libraries(facet_make_sample PRIVATE facet_options)
add_custom_target(sample
  COMMAND facet_make_sample ${PROJECT_SOURCE_DIR}/samples/bracket.stl
  COMMENT "Generating samples/bracket.stl"
  VERBATIM)
