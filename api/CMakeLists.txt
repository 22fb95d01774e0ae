add_library(dambreak_api json/case_json.cpp json/json_input.cpp json/result_json.cpp presets/presets.cpp formats/csv_series.cpp formats/vtk_frames.cpp
  render/png_image.cpp render/pictures.cpp render/bitmap_font.cpp render/colour_scale.cpp render/frame_picture.cpp
  render/gif_animation.cpp)
# libpng (Debian's libpng-dev) encodes the particle snapshots.
find_package(PNG REQUIRED)
# giflib (Debian's libgif-dev) encodes the animations: small, and GIF plays in every browser.
find_package(GIF REQUIRED)
target_link_libraries(dambreak_api PUBLIC dambreak_engine nlohmann_json::nlohmann_json PNG::PNG GIF::GIF)
