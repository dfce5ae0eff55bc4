facet_add_gtest(test_raster unit
  SOURCES test_framebuffer.cpp test_lighting.cpp test_clipper.cpp test_coverage.cpp test_edge_function.cpp test_renderer.cpp
    test_line_raster.cpp test_point_raster.cpp test_polygon_mode.cpp test_color_mask.cpp test_scissor.cpp test_stencil.cpp test_blending.cpp
    test_texture.cpp test_fog.cpp test_textured_triangle.cpp test_texture_lanes.cpp test_varyings.cpp
  LIBS facet_raster)
