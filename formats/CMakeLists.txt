# formats/: readers and writers into the scene model. No rasterizer.
add_library(facet_formats
  load_error.cpp
  scene.cpp
  scene_view.cpp
  texture_file.cpp
  io/file_io.cpp
  mesh_build.cpp
  position_welder.cpp
  stl/stl.cpp
  io/image_io.cpp
  io/png_writer.cpp
  io/gif_writer.cpp
  io/gzip.cpp
  vrml/vrml_tokenizer.cpp
  vrml/vrml_parser.cpp
  vrml/vrml_build.cpp
  vrml/vrml_extrusion.cpp
  vrml/vrml1.cpp
  vrml/vrml2.cpp
  vrml/vrml_url.cpp
  vrml/vrml_texture.cpp
  vrml/vrml_texture_transform.cpp
  vrml/texture_coords.cpp
  vrml/vrml.cpp
  model_file.cpp
  model_usage.cpp
  io/atomic_file.cpp
  stl/stl_writer.cpp
  vrml/vrml_writer.cpp
  check/stored_facets.cpp
  check/edge_map.cpp
  check/vertex_on_edge.cpp
  check/self_intersections.cpp
  check/check_report.cpp
  check/mesh_check.cpp
  check/mesh_repair.cpp
)
target_include_directories(facet_formats PUBLIC ${PROJECT_SOURCE_DIR} ${GLM_INCLUDE_DIR}
  PRIVATE ${FASTFLOAT_INCLUDE_DIR} ${STB_INCLUDE_DIR})
# libstb (Debian) carries the stb_image / stb_image_write implementations.
target_link_libraries(facet_formats PUBLIC facet_options PRIVATE stb Threads::Threads ZLIB::ZLIB GIF::GIF)
