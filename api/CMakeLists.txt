add_library(dambreak_api case_json.cpp json_input.cpp formats/csv_series.cpp formats/vtk_frames.cpp result_json.cpp presets.cpp stability_suite.cpp comparison.cpp study.cpp
  render/png_image.cpp render/pictures.cpp)
# libpng (Debian's libpng-dev) encodes the particle snapshots.
find_package(PNG REQUIRED)
target_link_libraries(dambreak_api PUBLIC dambreak_engine nlohmann_json::nlohmann_json PNG::PNG)
