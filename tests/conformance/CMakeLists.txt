# tests/conformance: facet::Renderer against Mesa (OSMesa llvmpipe), scene by scene.
facet_add_gtest(test_conformance conformance
  SOURCES conformance_test.cpp
  LIBS facet_raster facet_osmesa_reference facet_test_scenes facet_formats)

# The same tests against Mesa's other CPU driver, softpipe, as a second reference: one ctest
# entry for the whole binary (Mesa picks the driver once per process).
add_test(NAME test_conformance_softpipe COMMAND test_conformance)
set_tests_properties(test_conformance_softpipe PROPERTIES LABELS conformance
  ENVIRONMENT "GALLIUM_DRIVER=softpipe")

# Cut sections with caps: the viewer's frame against Mesa given the same calls.
facet_add_gtest(test_conformance_cuts conformance
  SOURCES conformance_cut_sections.cpp
  LIBS facet_viewer facet_osmesa_reference facet_test_scenes)

# The user interface (frontends/viewer/ui_draw.h) against Dear ImGui's own OpenGL 2 back end
# (in libimgui-dev's libimgui.a), which runs on Mesa's GL: libimgui before libOSMesa.
facet_add_gtest(test_conformance_ui conformance
  SOURCES conformance_ui.cpp
  LIBS facet_test_ui facet_osmesa_reference ${IMGUI_LIBRARY} PkgConfig::OSMESA)
