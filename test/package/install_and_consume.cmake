# cmake -DBUILD_DIR=... -DCONSUMER_DIR=... -DWORK_DIR=... -DGENERATOR=... -DCXX_COMPILER=...
#       -DBUILD_TYPE=... [-DCHECK_CLI=ON] -P install_and_consume.cmake
# 1. cmake --install BUILD_DIR into a fresh prefix; 2. configure, build and run the consumer
# against that prefix only (and, with CHECK_CLI, run the installed `hfvc --version`); 3. check that
# asking for a component that was not built fails.
foreach(var BUILD_DIR CONSUMER_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_and_consume.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()

string(RANDOM LENGTH 8 tag)
set(root "${WORK_DIR}/run-${tag}")
set(prefix "${root}/prefix")

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
set(consumer_args -G "${GENERATOR}" -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${prefix}
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DHFVC_EXPECTED_PREFIX=${prefix})
run("configuring the consumer" ${CMAKE_COMMAND} -S "${CONSUMER_DIR}" -B "${root}/build"
  ${consumer_args})
run("building the consumer" ${CMAKE_COMMAND} --build "${root}/build")

run("running the consumer" "${root}/build/hfvc_consumer"
  "${prefix}/share/hfvc/problems/block_tilting_00deg.json")
if(NOT run_output MATCHES "\"status\": \"solved\"")
  message(FATAL_ERROR "the consumer printed no solved action:\n${run_output}")
endif()
if(CHECK_CLI)
  run("the installed hfvc --version" "${prefix}/bin/hfvc" --version)
  if(NOT run_output MATCHES "^hfvc [0-9]+\\.[0-9]+\\.[0-9]+")
    message(FATAL_ERROR "the installed hfvc printed no version: ${run_output}")
  endif()
endif()

execute_process(COMMAND ${CMAKE_COMMAND} -S "${CONSUMER_DIR}" -B "${root}/build-missing"
  ${consumer_args} -DHFVC_EXTRA_COMPONENT=no_such_component
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(rc EQUAL 0)
  message(FATAL_ERROR "find_package(hfvc COMPONENTS no_such_component) did not fail")
endif()

file(REMOVE_RECURSE "${root}")
message(STATUS "installed to a fresh prefix, built and ran the consumer")
