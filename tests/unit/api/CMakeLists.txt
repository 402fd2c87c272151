# The public API (render/api/): rendering through it matches the internal frame loop bit for bit, both device
# paths work, bad input comes back as rt::Error, and its headers keep the heavy third-party headers out.
# frame_loop.cpp is the `gridlight` executable's loop (runtime/cli), compiled in as the reference.
gridlight_add_test(api_tests
  SOURCES api_render_test.cpp api_errors_test.cpp api_headers_test.cpp ${PROJECT_SOURCE_DIR}/runtime/cli/frame_loop.cpp
  LIBS gridlight::gpu_test_support
  LABELS "unit;gpu;api")
