find_package(GTest REQUIRED)
include(GoogleTest)

# hfvc_add_gtest(name SOURCES a.cpp ... LIBS lib ...): one GoogleTest binary, registered with ctest.
function(hfvc_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock hfvc::hfvc ${T_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/test)
  target_compile_definitions(${name} PRIVATE
    HFVC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HFVC_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/examples/problems"
    HFVC_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/test/data")
  hfvc_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endfunction()

# One folder per area; each has its own CMakeLists.txt. Areas of optional parts follow their option.
set(areas core io crosscheck model package)
if(HFVC_BUILD_CONTROLLER)
  list(APPEND areas ati abb control)
endif()
if(HFVC_BUILD_SIM AND HFVC_BUILD_CONTROLLER)
  list(APPEND areas cell demo)
endif()
foreach(area ${areas})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
