# rd flash: firmware images onto robots over the radio.
add_library(rd_flash STATIC src/flasher.cpp src/image_file.cpp)
target_include_directories(rd_flash PUBLIC include)
target_link_libraries(rd_flash PUBLIC rd_radio PRIVATE fmt::fmt)
rd_target_defaults(rd_flash)
