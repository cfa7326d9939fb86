# cmake -DIN=file -DOUT=file.cpp -DNAME=symbol -P embed_text.cmake: writes a
# C++ source defining `const char* const NAME` holding the file's text.
file(READ ${IN} text)
string(FIND "${text}" ")wnsembed\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw string delimiter")
endif()
file(WRITE ${OUT}.tmp "// Generated from ${IN} by embed_text.cmake; do not edit.\nnamespace wns::idl {\nextern const char* const ${NAME};\nconst char* const ${NAME} = R\"wnsembed(${text})wnsembed\";\n}  // namespace wns::idl\n")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
