# Generates the C++ source that holds the report's page template (engine/report/template/):
#   cmake -DSRC_DIR=<template dir> -DOUT=<file.cpp> -P embed_template.cmake
# Each file becomes one raw string literal (mast::report::kTemplateHtml, kTemplateCss,
# kTemplateJs), so the mast binary writes the page without reading any file of its own.
set(out "// generated from engine/report/template/ by engine/report/embed_template.cmake\n")
string(APPEND out "#include \"report/report.hpp\"\n\nnamespace mast::report {\n")
foreach(pair "kTemplateHtml:report.html" "kTemplateCss:report.css" "kTemplateJs:report.js")
  string(REPLACE ":" ";" parts "${pair}")
  list(GET parts 0 name)
  list(GET parts 1 file)
  file(READ "${SRC_DIR}/${file}" content)
  string(FIND "${content}" ")MAST_TEMPLATE\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${file} contains the raw-string delimiter )MAST_TEMPLATE\"")
  endif()
  string(APPEND out "const char* const ${name} = R\"MAST_TEMPLATE(${content})MAST_TEMPLATE\";\n")
endforeach()
string(APPEND out "\n}  // namespace mast::report\n")
# rewrite only on change, so an unchanged template does not rebuild
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
  if(old STREQUAL out)
    return()
  endif()
endif()
file(WRITE "${OUT}" "${out}")
