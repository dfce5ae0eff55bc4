facet_add_gtest(test_raster unit
  SOURCES test_framebuffer.cpp test_lighting.cpp test_clipper.cpp test_coverage.cpp test_renderer.cpp
  LIBS facet_raster)
