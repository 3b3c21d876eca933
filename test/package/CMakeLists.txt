# Installs this build tree into a temporary prefix and builds and runs a consumer project that uses
# find_package(hfvc) (consumer/), so that what is installed is what a user gets.
if(TARGET hfvc_cli)
  set(hfvc_cli_installed ON)
else()
  set(hfvc_cli_installed OFF)
endif()
add_test(NAME package_install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DCHECK_CLI=${hfvc_cli_installed}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(package_install_and_consume PROPERTIES TIMEOUT 900 LABELS package)
