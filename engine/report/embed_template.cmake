# Generates the C++ source that holds the report's page template (engine/report/template/):
#   cmake -DSRC_DIR=<template dir> -DOUT=<file.cpp> -P embed_template.cmake
# Each becomes one raw string literal (mast::report::kTemplateHtml, kTemplateCss, kTemplateJs:
# the script's parts joined in order), so the mast binary writes the page without reading any
# file of its own.
set(out "// generated from engine/report/template/ by engine/report/embed_template.cmake\n")
string(APPEND out "#include \"report/report.hpp\"\n\nnamespace mast::report {\n")
# the page script is kept in parts of one concept each (report_N_*.js), joined in order
set(js_parts report_1_common.js report_2_scene.js report_3_run.js report_3r_reapproach.js
    report_3s_separation_loads.js report_4_mc.js report_5_selftest.js)
string(REPLACE ";" "+" js_files "${js_parts}")
foreach(pair "kTemplateHtml:report.html" "kTemplateCss:report.css" "kTemplateJs:${js_files}")
  string(REPLACE ":" ";" parts "${pair}")
  list(GET parts 0 name)
  list(GET parts 1 files)
  string(REPLACE "+" ";" files "${files}")
  set(content "")
  foreach(file ${files})
    file(READ "${SRC_DIR}/${file}" part)
    string(APPEND content "${part}")
  endforeach()
  string(FIND "${content}" ")MAST_TEMPLATE\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${files} contains the raw-string delimiter )MAST_TEMPLATE\"")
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
