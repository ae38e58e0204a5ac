# aeroform_text: glyph atlas from the shipped DejaVu fonts (FreeType)
find_package(Freetype REQUIRED)
add_library(aeroform_text STATIC text.cc)
target_link_libraries(aeroform_text PUBLIC aeroform_draw aeroform_io PRIVATE Freetype::Freetype aeroform_flags)
