# aeroform_frames: PNG sequences written in order by encoder threads
find_package(Threads REQUIRED)
add_library(aeroform_frames STATIC contact_sheet.cc frame_sink.cc)
target_link_libraries(aeroform_frames PUBLIC aeroform_image aeroform_io aeroform_text Threads::Threads
                      PRIVATE aeroform_flags)
