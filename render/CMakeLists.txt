# ---- render: offscreen frames (OSMesa) and PNG files; engine/ knows nothing of it ---
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)

# The replay page (render/view/) compiled in, so that `scoutsim view` needs no files.
set(_view_dir ${CMAKE_CURRENT_SOURCE_DIR}/view)
set(_view_assets ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cpp)
# The page's script, in the order it runs.
set(_view_js ${_view_dir}/data.js ${_view_dir}/scene.js ${_view_dir}/plots.js ${_view_dir}/page.js)
string(REPLACE ";" "|" _view_js_arg "${_view_js}")
add_custom_command(
  OUTPUT ${_view_assets}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_view_assets} -DHTML=${_view_dir}/view.html
          "-DJS=${_view_js_arg}" -P ${_view_dir}/embed.cmake
  DEPENDS ${_view_dir}/view.html ${_view_js} ${_view_dir}/embed.cmake
  COMMENT "Embedding the replay page (render/view)"
  VERBATIM)

add_library(scoutsim_render STATIC
  camera.cpp
  gl_library.cpp
  scene.cpp
  mesh.cpp
  gl_renderer.cpp
  overlay.cpp
  png_io.cpp
  frame_recorder.cpp
  video.cpp
  program.cpp
  log_table.cpp
  view_page.cpp
  ${_view_assets}
)
target_include_directories(scoutsim_render PUBLIC ${PROJECT_SOURCE_DIR})
# OSMesa is opened with dlopen when a frame is first drawn (gl_library.h), so only its
# headers are used here; the soname to open is the one this build found.
find_library(_osmesa_library NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
get_filename_component(_osmesa_real ${_osmesa_library} REALPATH)
get_filename_component(_osmesa_file ${_osmesa_real} NAME)
string(REGEX MATCH "^lib[^.]+\\.so\\.[0-9]+" _osmesa_soname "${_osmesa_file}")
if(NOT _osmesa_soname)
  set(_osmesa_soname "libOSMesa.so.8")
endif()
target_include_directories(scoutsim_render PRIVATE ${OSMESA_INCLUDE_DIRS})
target_compile_definitions(scoutsim_render PRIVATE SCOUTSIM_OSMESA_SONAME="${_osmesa_soname}")
target_link_libraries(scoutsim_render PUBLIC scoutsim_engine PRIVATE PkgConfig::PNG ${CMAKE_DL_LIBS})
