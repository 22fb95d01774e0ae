# The built-in cases are JSON files; each goes into the library as a raw string, and editing one
# re-runs this step (CMAKE_CONFIGURE_DEPENDS).
file(GLOB preset_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/presets/cases/*.json)
list(SORT preset_files)
set(DAMBREAK_EMBEDDED_CASES "")
foreach(file ${preset_files})
  file(READ ${file} text)
  get_filename_component(name ${file} NAME_WE)
  string(APPEND DAMBREAK_EMBEDDED_CASES "    {\"${name}\", R\"case_json(${text})case_json\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
endforeach()
configure_file(presets/embedded_cases.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_cases.cpp @ONLY)

add_library(dambreak_api json/case_json.cpp json/outline_json.cpp json/json_input.cpp json/result_json.cpp presets/presets.cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_cases.cpp formats/csv_series.cpp formats/vtk_frames.cpp
  render/png_image.cpp render/pictures.cpp render/bitmap_font.cpp render/colour_scale.cpp render/frame_picture.cpp
  render/gif_animation.cpp)
# libpng (Debian's libpng-dev) encodes the particle snapshots.
find_package(PNG REQUIRED)
# giflib (Debian's libgif-dev) encodes the animations: small, and GIF plays in every browser.
find_package(GIF REQUIRED)
target_link_libraries(dambreak_api PUBLIC dambreak_engine nlohmann_json::nlohmann_json PNG::PNG GIF::GIF)
