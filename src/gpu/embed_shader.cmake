# Turns one GLSL file into a .cpp holding it as a raw string literal, so the binary carries its shaders.
# cmake -DINPUT=<shader> -DOUTPUT=<cpp> -DSYMBOL=<kName> -P embed_shader.cmake
file(READ "${INPUT}" source)
string(FIND "${source}" ")glsl\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string terminator )glsl\"")
endif()
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT} by embed_shader.cmake: edit the shader, not this file.\n"
  "#include \"gpu/shader_sources.hpp\"\n\n"
  "namespace glskin::gpu::shaders {\n"
  "extern const char* const ${SYMBOL};\n"
  "const char* const ${SYMBOL} = R\"glsl(${source})glsl\";\n"
  "}  // namespace glskin::gpu::shaders\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
