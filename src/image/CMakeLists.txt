# glskin_image: PNG read (Debian's compiled stb: no STB_*_IMPLEMENTATION here) and write (zlib), image metrics,
# diff images, contact sheets and text (stb_truetype, a built-in bitmap fallback). No GL.
add_library(glskin_image STATIC
  image.cpp
  png_io.cpp
  atomic_file.cpp
  compare.cpp
  layout.cpp
  text.cpp
  bitmap_font.cpp
  truetype_font.cpp
  premultiplied.cpp
  hdr_io.cpp
)
target_link_libraries(glskin_image
  PUBLIC glskin_options
  PRIVATE PkgConfig::STB ZLIB::ZLIB
)
glskin_install_library(glskin_image image HEADERS
  image/image.hpp
  image/png_io.hpp
  image/compare.hpp)
