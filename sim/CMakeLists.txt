# The simulated cell: robot emulator (EGM + RWS, abb/), sensor emulators (RDT + CAN, ati/) and
# the MuJoCo world (cell/). Never includes controller/: both sides speak the wire protocols.
foreach(part abb ati cell)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
