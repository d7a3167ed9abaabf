# The one topic table (components/common/dds/topics.hpp): its QoS profiles exist in
# deploy/profiles/qos.xml and make real writers and readers, its types are the generated
# ones, and docs/COMPONENTS.md lists exactly its rows.
pasillo_add_test(test_topic_table
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_topic_table.cpp
  LIBS pasillo_testkit_dds)

# A recorded message back as the generated message (components/common/dds/recorded_message.hpp).
pasillo_add_test(test_recorded_message
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_recorded_message.cpp
  LIBS pasillo_recorded_message)
target_include_directories(test_recorded_message PRIVATE ${PROJECT_SOURCE_DIR})

# The ROS 2 .msg files against the bytes our writers send: every topic's generated type
# serialised and decoded again by walking the shipped .msg fields only (docs/ROS2.md).
pasillo_add_test(test_msg_wire
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_msg_wire.cpp
  LIBS pasillo_cli_live pasillo::dds)
target_include_directories(test_msg_wire PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_msg_wire PRIVATE
  PASILLO_ROS2_PACKAGE_DIR="${PASILLO_ROS2_PACKAGE_DIR}"
  PASILLO_MSG_DIR="${CMAKE_BINARY_DIR}/idl/msg")
add_dependencies(test_msg_wire pasillo_ros2_package pasillo_msg_definitions)
