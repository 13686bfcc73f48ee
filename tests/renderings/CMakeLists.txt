# Tests of renderings/: pixels of known states, a golden image, determinism, PNG, sheets, videos.
susano_add_test(NAME renderings_tests
  SOURCES
    frame_source_test.cpp
    image_test.cpp
    renderer_test.cpp
    sequence_test.cpp
    ssl_log_frames_test.cpp
  LIBS susano_renderings)
