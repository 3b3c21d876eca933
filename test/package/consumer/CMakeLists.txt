# A project outside hfvc that uses the installed package: find_package(hfvc), link, solve.
cmake_minimum_required(VERSION 3.22)
project(hfvc_consumer LANGUAGES CXX)

find_package(hfvc 0.1 REQUIRED COMPONENTS io ${HFVC_EXTRA_COMPONENT})
if(HFVC_EXPECTED_PREFIX AND NOT hfvc_DIR MATCHES "^${HFVC_EXPECTED_PREFIX}/")
  message(FATAL_ERROR "found hfvc in ${hfvc_DIR}, not under ${HFVC_EXPECTED_PREFIX}")
endif()

add_executable(hfvc_consumer main.cpp)
target_link_libraries(hfvc_consumer PRIVATE hfvc::hfvc hfvc::io)
# Every other installed component must resolve what it links, too.
foreach(component IN LISTS hfvc_AVAILABLE_COMPONENTS)
  target_link_libraries(hfvc_consumer PRIVATE hfvc::${component})
endforeach()
