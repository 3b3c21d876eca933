# Defines the target hfvc_egm_proto (the generated C++ of egm.proto) once per build tree.
# Included by controller/abb and sim/abb: both speak this wire contract, and a single target keeps
# the descriptor "egm.proto" registered only once in any program that links both.
if(NOT TARGET hfvc_egm_proto)
  find_package(Protobuf REQUIRED)
  add_library(hfvc_egm_proto STATIC)
  set_target_properties(hfvc_egm_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
  set(_hfvc_egm_proto_out ${CMAKE_BINARY_DIR}/generated/hfvc_egm_proto)
  file(MAKE_DIRECTORY ${_hfvc_egm_proto_out})
  target_sources(hfvc_egm_proto PRIVATE ${CMAKE_CURRENT_LIST_DIR}/egm.proto)
  protobuf_generate(TARGET hfvc_egm_proto LANGUAGE cpp
    APPEND_PATH
    PROTOC_OUT_DIR ${_hfvc_egm_proto_out})
  target_include_directories(hfvc_egm_proto PUBLIC $<BUILD_INTERFACE:${_hfvc_egm_proto_out}>)
  target_link_libraries(hfvc_egm_proto PUBLIC protobuf::libprotobuf)
  hfvc_install_component(hfvc_egm_proto egm_proto DEPENDS "Protobuf")
endif()
