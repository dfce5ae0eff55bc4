# tests/formats: the readers (STL now, VRML later), the scene model, welding and normals, PNG I/O.
facet_add_gtest(test_formats unit
  SOURCES test_stl.cpp test_mesh_build.cpp test_position_welder.cpp test_load_error.cpp test_ascii_case.cpp
          test_scene.cpp test_image_io.cpp test_png_writer.cpp
  LIBS facet_formats ZLIB::ZLIB)
facet_add_gtest(test_writers unit
  SOURCES test_writers.cpp test_model_usage.cpp test_vrml_texture_transform.cpp
  LIBS facet_formats ZLIB::ZLIB stb)
target_include_directories(test_writers PRIVATE ${STB_INCLUDE_DIR})
facet_add_corpus_gtest(test_formats_corpus
  SOURCES test_formats_corpus.cpp
  LIBS facet_formats)
facet_add_gtest(test_vrml unit
  SOURCES test_vrml.cpp test_vrml_regressions.cpp test_vrml_extrusion.cpp test_scene_view.cpp
          test_vrml_texture.cpp test_vrml_url.cpp
  LIBS facet_formats ZLIB::ZLIB stb)
target_include_directories(test_vrml PRIVATE ${STB_INCLUDE_DIR})
facet_add_corpus_gtest(test_vrml_corpus
  SOURCES test_vrml_corpus.cpp
  LIBS facet_formats)
# formats/check: the STL rules of `facet check` on hand-made meshes, the facets as stored, the
# repairs (tests/formats/check_meshes.h), and the corpus against admesh.
facet_add_gtest(test_check unit
  SOURCES test_mesh_check.cpp test_edge_map.cpp test_stored_facets.cpp test_mesh_repair.cpp
  LIBS facet_formats ZLIB::ZLIB)
facet_add_corpus_gtest(test_check_corpus
  SOURCES test_check_corpus.cpp
  LIBS facet_formats)
