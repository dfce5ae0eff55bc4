# raster/: the fixed pipeline. No file formats, no SDL.
# raster/detail/: the renderer's private stages (vertex stage, binning); their headers are included
# only by raster/*.cpp and raster/detail/*.cpp, never by users of raster/ or by other modules.
add_library(facet_raster
  framebuffer.cpp
  accumulation.cpp
  state.cpp
  renderer.cpp
  detail/vertex_stage.cpp
  detail/triangle_binning.cpp
  detail/line_binning.cpp
  thread_pool.cpp
  lighting.cpp
  clipper.cpp
  triangle_raster.cpp
  line_raster.cpp
  point_raster.cpp
  texture.cpp
  fog.cpp
  fragment_texture.cpp
  varyings.cpp
  textured_triangle.cpp
)
target_include_directories(facet_raster PUBLIC ${PROJECT_SOURCE_DIR} ${GLM_INCLUDE_DIR})
target_link_libraries(facet_raster PUBLIC facet_options Threads::Threads)
