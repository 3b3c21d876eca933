find_package(CLI11 REQUIRED)

# The `hfvc` command: one file per subcommand (apps/hfvc/cmd_<name>.cpp), registered in main.cpp.
add_executable(hfvc_cli hfvc/main.cpp)
set_target_properties(hfvc_cli PROPERTIES OUTPUT_NAME hfvc)
target_link_libraries(hfvc_cli PRIVATE hfvc::hfvc CLI11::CLI11)
hfvc_set_warnings(hfvc_cli)
install(TARGETS hfvc_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Subcommands append their sources and libraries below, one block each.
# [solve]
# [example]
# [ft-read]
# [demo]

# The `hfvc_controller` program.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/hfvc_controller/main.cpp)
  add_subdirectory(hfvc_controller)
endif()
