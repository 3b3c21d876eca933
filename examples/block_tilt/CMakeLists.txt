# hfvc::block_tilt: the block-tilt task (hybrid, velocity and force strategies) for
# hfvc_controller's `task: {name: block-tilt}` (docs/demo.md).
add_library(hfvc_block_tilt STATIC src/block_tilt_task.cpp)
add_library(hfvc::block_tilt ALIAS hfvc_block_tilt)
target_include_directories(hfvc_block_tilt PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hfvc_block_tilt PUBLIC hfvc::control)
hfvc_set_warnings(hfvc_block_tilt)
