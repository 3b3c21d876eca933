# Compiled parts of the library. Each part is its own target hfvc::<part>.
foreach(part io ipopt nlopt)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
set(HFVC_EXPORTED_COMPONENTS ${HFVC_EXPORTED_COMPONENTS} PARENT_SCOPE)
