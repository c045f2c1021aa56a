add_library(glskin_math STATIC
  placeholder.cpp
)
target_link_libraries(glskin_math PUBLIC glskin_options)
