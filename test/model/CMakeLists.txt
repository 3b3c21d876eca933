# Tests of include/hfvc/model/ (rigid-body math, contacts, guards, goals, scenes) and the examples.
hfvc_add_gtest(test_model
  SOURCES test_rigid_body.cpp test_point_contact.cpp test_guards_goals.cpp test_scene_model.cpp)
hfvc_add_gtest(test_model_io SOURCES test_scene_file.cpp LIBS hfvc::model_io)
hfvc_add_gtest(test_model_examples
  SOURCES test_block_tilting.cpp test_examples.cpp LIBS hfvc::io)

# `hfvc example`, run as the real built program.
if(TARGET hfvc_cli)
  hfvc_add_gtest(test_cli_example SOURCES test_cli_example.cpp LIBS hfvc::io)
  target_compile_definitions(test_cli_example PRIVATE HFVC_CLI="$<TARGET_FILE:hfvc_cli>")
  add_dependencies(test_cli_example hfvc_cli)
endif()
