# aeroform_offscreen: the dashboard drawn into pixels in process (a GL context, the glyph atlas,
# the renderer): what the program's frame pipeline and the Python module's frames share
add_library(aeroform_offscreen STATIC offscreen.cc)
target_link_libraries(aeroform_offscreen PUBLIC aeroform_dashboard aeroform_gl aeroform_image aeroform_io
                      PRIVATE aeroform_flags)
