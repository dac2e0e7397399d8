# The editor: Dear ImGui + GLFW + OpenGL 3.3, with an OSMesa headless mode.
find_package(glfw3 3.3 REQUIRED)
find_package(X11 REQUIRED)  # the motion events' server times (platform/x11_motion_times.cpp)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)  # the music's sound (platform/sdl_audio.cpp): audio only
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)  # videos (platform/video_writer.cpp)

# Debian ships the ImGui backends as sources; compile them against our GL
# function-pointer loader (force-included), so GL calls go to whichever
# context is current (GLFW or OSMesa).
set(IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends)
add_library(sketchmimic_imgui_backends STATIC
  ${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
  ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
target_compile_definitions(sketchmimic_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM PUBLIC GLFW_INCLUDE_NONE)
target_compile_options(sketchmimic_imgui_backends PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/render/gl.hpp -w)
target_include_directories(sketchmimic_imgui_backends PUBLIC /usr/include/imgui/backends ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sketchmimic_imgui_backends PUBLIC PkgConfig::IMGUI glfw)

# Shaders (shaders/*.vert, *.frag) are embedded as string constants.
file(GLOB SKETCHMIMIC_SHADERS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.frag)
set(SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/render/shaders.hpp)
string(REPLACE ";" "|" SKETCHMIMIC_SHADER_LIST "${SKETCHMIMIC_SHADERS}")
add_custom_command(
  OUTPUT ${SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${SHADER_HEADER} "-DSHADERS=${SKETCHMIMIC_SHADER_LIST}"
          -P ${CMAKE_SOURCE_DIR}/scripts/embed_shaders.cmake
  DEPENDS ${SKETCHMIMIC_SHADERS} ${CMAKE_SOURCE_DIR}/scripts/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

file(GLOB_RECURSE SKETCHMIMIC_UI_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SKETCHMIMIC_UI_LIB_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${SKETCHMIMIC_EDITOR_STATE_SOURCES})
add_library(sketchmimic_ui STATIC ${SKETCHMIMIC_UI_LIB_SOURCES} ${SHADER_HEADER})
target_include_directories(sketchmimic_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(sketchmimic_ui PUBLIC sketchmimic_core sketchmimic_editor_state sketchmimic_imgui_backends
                      PkgConfig::OSMESA PkgConfig::STB glfw X11::X11 PkgConfig::SDL2 PkgConfig::FFMPEG)
target_compile_options(sketchmimic_ui PRIVATE -Wall -Wextra -Wno-unused-parameter -Werror=return-type)

add_executable(sketchmimic-editor main.cpp)
target_link_libraries(sketchmimic-editor PRIVATE sketchmimic_ui)
