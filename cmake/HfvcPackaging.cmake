# Packaging of the compiled parts of hfvc (hfvc::io, hfvc::ipopt, hfvc::controller, ...).
#
# hfvc_install_component(<target> <component>
#                        [DEPENDS "<package> [args...]" ...]
#                        [PKG_CONFIG "<prefix> <module>" ...])
#
# Installs <target> into the export set hfvc-targets as hfvc::<component> and records what a
# consumer's find_package(hfvc) must find first so that the imported target resolves:
#   DEPENDS     one entry per CMake package, written as the arguments of find_dependency(), e.g.
#               "nlohmann_json 3.11" or "Protobuf". Every imported target the component links (also
#               PRIVATE: a static library's private links reach the consumer's link line).
#   PKG_CONFIG  one entry per pkg-config module found with
#               pkg_check_modules(<prefix> REQUIRED IMPORTED_TARGET <module>), e.g. "IPOPT ipopt".
# The config (cmake/hfvc-config.cmake.in) then runs these lookups, and
# find_package(hfvc COMPONENTS <component>) fails when the component was not built.
# hfvc_check_exported_dependencies(), called once after every add_subdirectory(), stops the
# configure step when a component links a namespaced imported target (Foo::bar) whose package it
# did not declare.

function(hfvc_install_component target component)
  cmake_parse_arguments(C "" "" "DEPENDS;PKG_CONFIG" ${ARGN})
  if(C_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "hfvc_install_component(${target}): unknown arguments ${C_UNPARSED_ARGUMENTS}")
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${component})
  install(TARGETS ${target} EXPORT hfvc-targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set_property(GLOBAL APPEND PROPERTY HFVC_COMPONENT_TARGETS ${target})
  set_property(GLOBAL APPEND PROPERTY HFVC_COMPONENTS ${component})
  set(packages "")
  foreach(dep IN LISTS C_DEPENDS)
    set_property(GLOBAL APPEND PROPERTY HFVC_FIND_DEPENDENCIES "find_dependency(${dep})")
    string(REGEX REPLACE " .*" "" package "${dep}")
    list(APPEND packages ${package})
  endforeach()
  foreach(entry IN LISTS C_PKG_CONFIG)
    if(NOT entry MATCHES "^([A-Za-z0-9_]+) +([^ ].*)$")
      message(FATAL_ERROR "hfvc_install_component(${target}): PKG_CONFIG \"${entry}\" must be "
        "\"<prefix> <module>\"")
    endif()
    set_property(GLOBAL APPEND PROPERTY HFVC_FIND_DEPENDENCIES
      "find_dependency(PkgConfig)"
      "pkg_check_modules(${CMAKE_MATCH_1} REQUIRED IMPORTED_TARGET ${CMAKE_MATCH_2})")
    list(APPEND packages PkgConfig)
  endforeach()
  set_property(TARGET ${target} PROPERTY HFVC_DECLARED_PACKAGES ${packages})
endfunction()

# The find_dependency() lines of every component, de-duplicated, one per line, in
# HFVC_FIND_DEPENDENCIES_CODE (for configure_package_config_file), and the component names in
# HFVC_COMPONENTS.
function(hfvc_collect_exported_dependencies)
  get_property(lines GLOBAL PROPERTY HFVC_FIND_DEPENDENCIES)
  get_property(components GLOBAL PROPERTY HFVC_COMPONENTS)
  list(REMOVE_DUPLICATES lines)
  list(JOIN lines "\n" code)
  set(HFVC_FIND_DEPENDENCIES_CODE "${code}" PARENT_SCOPE)
  set(HFVC_COMPONENTS "${components}" PARENT_SCOPE)
endfunction()

function(hfvc_check_exported_dependencies)
  get_property(targets GLOBAL PROPERTY HFVC_COMPONENT_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(declared ${target} HFVC_DECLARED_PACKAGES)
    # Packages the core config always finds.
    list(APPEND declared Eigen3 Threads hfvc)
    get_target_property(links ${target} LINK_LIBRARIES)
    get_target_property(interface_links ${target} INTERFACE_LINK_LIBRARIES)
    foreach(item IN LISTS links interface_links)
      if(item MATCHES "^([A-Za-z0-9_.+-]+)::" AND TARGET ${item})
        get_target_property(imported ${item} IMPORTED)
        if(imported AND NOT CMAKE_MATCH_1 IN_LIST declared)
          message(FATAL_ERROR "${target} links ${item} but declares no dependency on the "
            "package ${CMAKE_MATCH_1}: add DEPENDS \"${CMAKE_MATCH_1}\" (or PKG_CONFIG) to its "
            "hfvc_install_component() call (cmake/HfvcPackaging.cmake)")
        endif()
      endif()
    endforeach()
  endforeach()
endfunction()
