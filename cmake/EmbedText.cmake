# Writes a text file into a C++ source as one raw string literal:
#   cmake -DIN=file.js -DOUT=file.cc -DNAME=kSymbol -DNAMESPACE=ns -P EmbedText.cmake
# The delimiter must not occur in the text (checked).
file(READ "${IN}" text)
string(FIND "${text}" ")tactus_embed\"" found)
if(NOT found EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter")
endif()
file(WRITE "${OUT}" "// Generated from ${IN} by cmake/EmbedText.cmake; do not edit.\n"
     "namespace ${NAMESPACE} {\nextern const char ${NAME}[];\n"
     "const char ${NAME}[] = R\"tactus_embed(${text})tactus_embed\";\n}\n")
