# The engine's layers (docs/design.md "Layers"): the core layer -- engine/core, environment,
# dynamics, geometry, sim and the model files of engine/scenario -- includes no JSON, file or
# process header and nothing of the layers above it (io: loader, outputs, report; campaigns:
# mc). Only engine/dynamics/ode_world.cpp includes ODE's headers.
# Usage: cmake -DSOURCE_DIR=<repo> -P check_core_includes.cmake
file(GLOB core_files
     ${SOURCE_DIR}/engine/core/*.?pp ${SOURCE_DIR}/engine/environment/*.?pp
     ${SOURCE_DIR}/engine/dynamics/*.?pp ${SOURCE_DIR}/engine/geometry/*.?pp
     ${SOURCE_DIR}/engine/sim/*.?pp)
foreach(model scenario.hpp dispersion_spec.hpp dispersion_names.hpp dispersion_names.cpp assembly.hpp assembly.cpp validate.hpp
        validate.cpp diagnostics.hpp diagnostics.cpp check_actuation.cpp check_work.cpp)
  list(APPEND core_files ${SOURCE_DIR}/engine/scenario/${model})
endforeach()
set(forbidden "nlohmann" "<fstream>" "<filesystem>" "<unistd.h>" "<sys/" "<signal.h>"
    "<csignal>" "\"output/" "\"report/" "\"mc/" "\"scenario/load_scenario" "\"scenario/json_object"
    "\"scenario/read_")
set(failures "")
foreach(f ${core_files})
  if(NOT EXISTS ${f})
    string(APPEND failures "\n  missing core file ${f}")
    continue()
  endif()
  file(STRINGS ${f} includes REGEX "^[ \t]*#[ \t]*include")
  foreach(line ${includes})
    foreach(bad ${forbidden})
      string(FIND "${line}" "${bad}" at)
      if(NOT at EQUAL -1)
        string(APPEND failures "\n  ${f}: ${line}")
      endif()
    endforeach()
  endforeach()
endforeach()
# ODE's headers: the OdeWorld wrapper only
file(GLOB_RECURSE engine_files ${SOURCE_DIR}/engine/*.?pp)
foreach(f ${engine_files})
  file(STRINGS ${f} includes REGEX "^[ \t]*#[ \t]*include[ \t]*<ode/")
  if(includes AND NOT f STREQUAL "${SOURCE_DIR}/engine/dynamics/ode_world.cpp")
    string(APPEND failures "\n  ${f}: ${includes} (only dynamics/ode_world.cpp includes ODE)")
  endif()
endforeach()
if(failures)
  message(FATAL_ERROR "layer violations:${failures}")
endif()
list(LENGTH core_files n)
message(STATUS "core layer: ${n} files, no JSON, file, process or upper-layer include")
