# hanim_viewer: Coin3D scene graphs, headless rendering through OSMesa, the SoQt window.
# Coin headers stay inside this folder (see docs/DESIGN.md).

set(_hanim_viewer_hint "Run scripts/setup to install the viewer's packages, or configure with -DHANIM_BUILD_VIEWER=OFF to build without the viewer.")

find_package(Coin QUIET)
if(NOT Coin_FOUND)
  message(FATAL_ERROR "hanim_viewer: Coin3D (CMake config 'Coin', package libcoin-dev) not found. ${_hanim_viewer_hint}")
endif()
find_package(SoQt QUIET)
if(NOT SoQt_FOUND)
  message(FATAL_ERROR "hanim_viewer: SoQt (CMake config 'SoQt', package libsoqt520-dev) not found. ${_hanim_viewer_hint}")
endif()
find_package(Qt5 QUIET COMPONENTS Widgets OpenGL)
if(NOT Qt5_FOUND)
  message(FATAL_ERROR "hanim_viewer: Qt5 Widgets/OpenGL (package qtbase5-dev) not found. ${_hanim_viewer_hint}")
endif()
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(OSMESA_LIBRARY OSMesa)
if(NOT OSMESA_INCLUDE_DIR OR NOT OSMESA_LIBRARY)
  message(FATAL_ERROR "hanim_viewer: OSMesa (GL/osmesa.h, libOSMesa; package libosmesa6-dev) not found. ${_hanim_viewer_hint}")
endif()
find_package(PNG QUIET)
if(NOT PNG_FOUND)
  message(FATAL_ERROR "hanim_viewer: libpng (package libpng-dev) not found. ${_hanim_viewer_hint}")
endif()
find_package(JPEG QUIET)
if(NOT JPEG_FOUND)
  message(FATAL_ERROR "hanim_viewer: libjpeg (package libjpeg-dev) not found. ${_hanim_viewer_hint}")
endif()
find_package(nlohmann_json QUIET)
if(NOT nlohmann_json_FOUND)
  message(FATAL_ERROR "hanim_viewer: nlohmann_json (package nlohmann-json3-dev) not found. ${_hanim_viewer_hint}")
endif()
message(STATUS "hanim_viewer: Coin ${Coin_VERSION}, SoQt ${SoQt_VERSION}, Qt ${Qt5_VERSION}, OSMesa ${OSMESA_LIBRARY}")

file(GLOB HANIM_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hanim_viewer ${HANIM_VIEWER_SOURCES})
add_library(hanim::viewer ALIAS hanim_viewer)
target_include_directories(hanim_viewer PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_include_directories(hanim_viewer PRIVATE ${OSMESA_INCLUDE_DIR})
# OSMesa comes first on the link line: Coin calls gl* by name, and those must resolve to
# OSMesa's entry points (not GLVND's libOpenGL, which has no vendor for an OSMesa context).
# Coin is public: the viewer's headers take SoNode* and return Sb* types.
target_link_libraries(hanim_viewer
  PUBLIC ${OSMESA_LIBRARY} hanim::core Coin::Coin
  PRIVATE SoQt::SoQt Qt5::Widgets Qt5::OpenGL PNG::PNG JPEG::JPEG nlohmann_json::nlohmann_json $<BUILD_INTERFACE:hanim_warnings>)
# Executables export our glXGetProcAddress(ARB) so that Coin's lookup by name finds them first
# (viewer/offscreen.cpp says why: OSMesa's extension functions for headless textures).
target_link_options(hanim_viewer INTERFACE
  "LINKER:--export-dynamic-symbol=glXGetProcAddress"
  "LINKER:--export-dynamic-symbol=glXGetProcAddressARB")
