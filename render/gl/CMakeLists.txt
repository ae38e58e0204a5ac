# aeroform_gl: the GL context (OSMesa) and the draw-list renderer
add_library(aeroform_gl STATIC context_osmesa.cc renderer.cc)
target_link_libraries(aeroform_gl PUBLIC aeroform_draw aeroform_text PRIVATE PkgConfig::OSMesa aeroform_flags)
